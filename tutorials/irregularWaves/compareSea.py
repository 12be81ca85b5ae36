"""Compare the irregular sea measured at the gauges with its target spectrum.

    compareSea.py [CASE]

Reads CASE/postProcessing/waveModel/targetSpectrum.dat (written by sphWaveFoam: one line
per component, f S_target amplitude phase), CASE/postProcessing/gauges/0/surfaceElevation.dat
and, from CASE/constant/waveProperties, Tp, the duration and the water depth. At each
gauge x the window is one whole duration D starting after the ramp (2 Tp) and the
travel x / c_g of the slowest component: the components sit on multiples of 1/D, so over
that window the record's periodogram puts each component on its own bin and the linear
sea's variance is exactly sum a_n^2 / 2. Prints Hm0 = 4 sqrt(m0) and the peak period
against the target and writes CASE/postProcessing/seaComparison/spectra.dat
(f, S_target, S at each gauge).
"""
import os
import re
import sys

import numpy as np

case = sys.argv[1] if len(sys.argv) > 1 else "."
g = 9.81


def keyword(text, name):
    m = re.search(r"^\s*" + name + r"\s+([-+0-9.eE]+)\s*;", text, re.M)
    if not m:
        sys.exit(f"compareSea: no {name} in {case}/constant/waveProperties")
    return float(m.group(1))


wp = open(os.path.join(case, "constant", "waveProperties")).read()
Tp, D, depth, Hs = keyword(wp, "Tp"), keyword(wp, "duration"), keyword(wp, "waterDepth"), keyword(wp, "Hs")

target = np.loadtxt(os.path.join(case, "postProcessing", "waveModel", "targetSpectrum.dat"), comments="#", ndmin=2)
f, S, a = target[:, 0], target[:, 1], target[:, 2]
df = f[1] - f[0] if len(f) > 1 else 1 / D
bins = np.rint(f * D).astype(int)


def wave_number(w):
    x = max(w * w * depth / g, np.sqrt(w * w * depth / g))
    for _ in range(60):
        th = np.tanh(x)
        x -= (x * th - w * w * depth / g) / (th + x * (1 - th * th))
    return x / depth


k = np.array([wave_number(2 * np.pi * fi) for fi in f])
c = 2 * np.pi * f / k
cg = 0.5 * c * (1 + 2 * k * depth / np.sinh(2 * k * depth))
cg_min = cg.min()

table = os.path.join(case, "postProcessing", "gauges", "0", "surfaceElevation.dat")
rows = [l for l in open(table) if l.strip() and not l.startswith("#")]
data = np.array([[float(v) for v in l.split()] for l in rows])
# Header lines "# Gauge N (x 0 0)" give the positions.
xs = [float(m.group(1)) for m in re.finditer(r"^# Gauge \d+ \(\s*(\S+)", open(table).read(), re.M)]
t = data[:, 0]
n_gauges = data.shape[1] - 1
if len(xs) != n_gauges:
    xs = [float("nan")] * n_gauges

Hm0_components = 4 * np.sqrt(np.sum(a * a) / 2)
peak = np.argmax(S)
print(f"# compareSea: {os.path.abspath(case)}")
print(f"target: JONSWAP Hs = {Hs:.4g} m, Tp = {Tp:.4g} s; the {len(f)} components "
      f"({f[0]:.4g}-{f[-1]:.4g} Hz, df = {df:.4g} Hz) carry Hm0 = {Hm0_components:.4g} m; "
      f"window: one duration D = {D:.4g} s per gauge")
print()
print("| gauge x [m] | window [s] | Hm0 [m] | vs Hs [%] | vs components [%] | Tp [s] | Tp error [bins] |")
print("|---|---|---|---|---|---|---|")
spectra = [f, S]
for j in range(n_gauges):
    eta = data[:, j + 1]
    ok = np.isfinite(eta)
    t0 = 2 * Tp + (xs[j] if np.isfinite(xs[j]) else 0) / cg_min
    t1 = t0 + D
    note = ""
    if t[ok][-1] < t1:
        t1 = t[ok][-1]
        t0 = max(0.0, t1 - D)
        note = " (run shorter than ramp + travel + D)"
    M = int(round(D / np.median(np.diff(t))))
    tu = t0 + (t1 - t0) * np.arange(M) / M
    e = np.interp(tu, t[ok], eta[ok])
    e = e - e.mean()
    m0 = np.mean(e * e)
    Hm0 = 4 * np.sqrt(m0)
    E = np.fft.rfft(e)
    amp = 2 * np.abs(E) / M
    inside = bins < len(amp)
    S_meas = np.full(len(f), np.nan)
    S_meas[inside] = amp[bins[inside]] ** 2 / (2 * df)
    spectra.append(S_meas)
    # Peak of the measured spectrum, smoothed over 3 components as a Welch estimate would be.
    smooth = np.convolve(np.nan_to_num(S_meas), np.ones(3) / 3, mode="same")
    Tp_meas = 1 / f[np.argmax(smooth)]
    bin_error = (1 / Tp_meas - 1 / Tp) / df
    print(f"| {xs[j]:.4g} | {t0:.4g}-{t1:.4g}{note} | {Hm0:.4g} | {100 * (Hm0 / Hs - 1):+.1f} | "
          f"{100 * (Hm0 / Hm0_components - 1):+.1f} | {Tp_meas:.4g} | {bin_error:+.2f} |")

out = os.path.join(case, "postProcessing", "seaComparison")
os.makedirs(out, exist_ok=True)
tmp = os.path.join(out, "spectra.dat.tmp")
with open(tmp, "w") as fh:
    fh.write("# f [Hz]  S_target [m^2/Hz]  " + "  ".join(f"S(x={x:.4g})" for x in xs) + "\n")
    np.savetxt(fh, np.column_stack(spectra), fmt="%.6g")
os.replace(tmp, os.path.join(out, "spectra.dat"))
print(f"\nSpectra: {os.path.join(out, 'spectra.dat')}")
