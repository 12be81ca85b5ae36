"""The wave's phase speed and first harmonic along the gauges of a flap-tank case.

    phaseSpeed.py [CASE] [-window T0 T1] [-xmax X]

For each gauge of postProcessing/gauges/*/surfaceElevation.dat with x <= X (default
2.25 lambda, before the beach), a least-squares fit of cos and sin at the paddle's
frequency over the window (default: 3.2-4.8 s scaled by the period, T0 = 8 T, T1 = 12 T)
gives the first-harmonic amplitude a1 and the phase phi(x). A straight line through
phi(x) - k_lin x (unwrapped) gives the measured wavenumber k = k_lin + slope, so
k / k_lin = c_lin / c at the paddle's frequency. Beside it, the Stokes prediction for the
measured amplitude, k / k_lin = 1 / (1 + (k a1)^2 / 2) (deep water, kd >= pi): a wave
that is slower than that is slowed by the numerics, and at a given energy flux a slower
wave is a higher one (a ~ c_g^-1/2).
"""
import glob
import os
import re
import sys

import numpy as np

g = 9.81


def word(path, key):
    m = re.search(r"^\s*" + key + r"\s+([-+0-9.eE]+)\s*;", open(path).read(), re.M)
    return float(m.group(1)) if m else None


def main(argv):
    case, window, xmax = ".", None, None
    i = 0
    while i < len(argv):
        if argv[i] == "-window":
            window = (float(argv[i + 1]), float(argv[i + 2]))
            i += 3
        elif argv[i] == "-xmax":
            xmax = float(argv[i + 1])
            i += 2
        elif argv[i] in ("-h", "-help"):
            print(__doc__)
            return 0
        else:
            case = argv[i]
            i += 1
    props = os.path.join(case, "constant", "waveProperties")
    d, H, L = word(props, "waterDepth"), word(props, "waveHeight"), word(props, "waveLength")
    if d is None or H is None or L is None:
        sys.exit(f"phaseSpeed: {props} needs waterDepth, waveHeight and waveLength")
    kLin = 2 * np.pi / L
    omega = np.sqrt(g * kLin * np.tanh(kLin * d))
    T = 2 * np.pi / omega
    window = window or (8 * T, 12 * T)
    xmax = xmax if xmax is not None else 2.25 * L

    tables = sorted(glob.glob(os.path.join(case, "postProcessing", "gauges", "*", "surfaceElevation.dat")))
    if not tables:
        sys.exit(f"phaseSpeed: no postProcessing/gauges/*/surfaceElevation.dat in {case}")
    text = open(tables[-1]).read()
    xs = [float(v) for v in re.findall(r"^# Gauge \d+ \(([-+0-9.eE]+) ", text, re.M)]
    data = np.loadtxt(tables[-1])
    t = data[:, 0]
    m = (t >= window[0]) & (t <= window[1])
    if m.sum() < 20:
        sys.exit(f"phaseSpeed: fewer than 20 samples in the window {window[0]:g} .. {window[1]:g} s")
    A = np.c_[np.cos(omega * t[m]), np.sin(omega * t[m])]
    rows = {}
    for col, x in enumerate(xs, start=1):
        if x > xmax or x in rows:
            continue
        e = data[m, col] - np.nanmean(data[m, col])
        a, b = np.linalg.lstsq(A, e, rcond=None)[0]
        rows[x] = (np.hypot(a, b), np.arctan2(b, a))
    x = np.array(sorted(rows))
    if len(x) < 2:
        sys.exit(f"phaseSpeed: fewer than two gauges with x <= {xmax:g} m")
    a1 = np.array([rows[v][0] for v in x])
    residual = np.unwrap([np.angle(np.exp(1j * (rows[v][1] - kLin * v))) for v in x])
    slope = np.polyfit(x, residual, 1)[0]
    k = kLin + slope
    stokes = 1 / (1 + 0.5 * (kLin * a1[0]) ** 2)

    print(f"# phaseSpeed: {os.path.abspath(case)}; T = {T:.5g} s, k_lin = {kLin:.5g} 1/m, "
          f"window {window[0]:.4g} .. {window[1]:.4g} s")
    print("| x [m] | x/lambda | 2 a1 / H | phase - k_lin x [deg] |")
    print("|---|---|---|---|")
    for v, amp, r in zip(x, a1, residual):
        print(f"| {v:g} | {v / L:.3g} | {2 * amp / H:.4f} | {np.degrees(r):+.1f} |")
    print(f"k / k_lin = {k / kLin:.4f} (phase speed {kLin / k:.4f} of linear theory); "
          f"Stokes for a1 = {a1[0]:.4g} m: {stokes:.4f}; difference {100 * (k / kLin - stokes):+.2f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
