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
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "cases"))
from caseData import caseArguments, firstHarmonic, gaugeTables, gravity, phaseLine, waveProperty  # noqa: E402


def main(argv):
    p = caseArguments(__doc__)
    p.add_argument("case", nargs="?", default=".")
    p.add_argument("-window", type=float, nargs=2, metavar=("T0", "T1"))
    p.add_argument("-xmax", type=float, metavar="X")
    a = p.parse_args(argv)
    case, window, xmax = a.case, a.window, a.xmax
    d, H, L = (waveProperty(case, key) for key in ("waterDepth", "waveHeight", "waveLength"))
    if d is None or H is None or L is None:
        sys.exit(f"phaseSpeed: {case}/constant/waveProperties needs waterDepth, waveHeight and waveLength")
    d, H, L = float(d), float(H), float(L)
    kLin = 2 * np.pi / L
    omega = np.sqrt(gravity(case) * kLin * np.tanh(kLin * d))
    T = 2 * np.pi / omega
    window = window or (8 * T, 12 * T)
    xmax = xmax if xmax is not None else 2.25 * L

    xs, data, _ = gaugeTables(case, "gauges")
    rows = {}
    for col, x in enumerate(xs, start=1):
        if x > xmax or x in rows:
            continue
        rows[x] = firstHarmonic(data[:, 0], data[:, col], omega, *window)
    x = np.array(sorted(rows))
    if len(x) < 2:
        sys.exit(f"phaseSpeed: fewer than two gauges with x <= {xmax:g} m")
    a1 = np.array([rows[v][0] for v in x])
    # the phase p of a cos(omega t - p) is k x for a wave cos(omega t - k x)
    residual = np.unwrap([np.angle(np.exp(1j * (rows[v][1] - kLin * v))) for v in x])
    slope = phaseLine(x, residual)[0]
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
