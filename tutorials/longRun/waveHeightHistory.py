"""Wave height at a gauge wave by wave over a long run, and its trend after the ramp.

    waveHeightHistory.py [CASE] [-gauge X]

    CASE    the case folder (default .)
    -gauge  x of the gauge [m] (default 2 lambda, the paper's gauge)

Reads constant/waveProperties (waterDepth, waveLength, ramp duration in periods) and every
postProcessing/gauges/<startTime>/surfaceElevation.dat (restarts joined in time order).
Zero-up-crossing waves of eta - mean(eta) after t0 = ramp + x/c_g + 1 period (the last
ramped wave has passed the gauge; c_g from the linear dispersion relation): the height
H = max - min of each wave. Then the mean H of each block of 10 periods from t0; the blocks
from period 20 to the end against their common mean (the long-run steadiness: within 2 %); the
trend: the least-squares slope of H against time, relative to the mean H, per 10 periods.
Steady means |trend| < 1 % per 10 periods: H within 1 % keeps the energy rho g H^2 / 8
within the 2 % of the paper's energy criterion from one 10-period window to the next.
Last, the fluid particles of the first and last time folders (tests/cases/readParticles.py).
"""
import glob
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "cases"))
from caseData import caseArguments  # noqa: E402

g = 9.81
parser = caseArguments(__doc__)
parser.add_argument("case", nargs="?", default=".")
parser.add_argument("-gauge", type=float, metavar="X")
options = parser.parse_args()
case, xGauge = options.case, options.gauge


def entry(text, key):
    m = re.search(r"\b" + key + r"\s+([-+0-9.eE]+)\s*;", text)
    if not m:
        sys.exit(f"waveHeightHistory: no {key} in {case}/constant/waveProperties")
    return float(m.group(1))


wp = open(os.path.join(case, "constant", "waveProperties")).read()
depth, wavelength = entry(wp, "waterDepth"), entry(wp, "waveLength")
ramp = entry(wp[wp.index("ramp"):], "duration") if re.search(r"\bramp\b", wp) else 0.0
k = 2 * np.pi / wavelength
omega = np.sqrt(g * k * np.tanh(k * depth))
period = 2 * np.pi / omega
cg = 0.5 * omega / k * (1 + 2 * k * depth / np.sinh(2 * k * depth))
if xGauge is None:
    xGauge = 2 * wavelength

# The gauge tables, restarts joined: a later start time overrides the earlier one from there on.
tables = sorted(glob.glob(os.path.join(case, "postProcessing", "gauges", "*", "surfaceElevation.dat")),
                key=lambda p: float(os.path.basename(os.path.dirname(p))))
if not tables:
    sys.exit(f"waveHeightHistory: no postProcessing/gauges/*/surfaceElevation.dat in {case}")
t, eta = np.empty(0), np.empty(0)
for path in tables:
    xs = [float(m.group(1)) for m in re.finditer(r"^# Gauge \d+ \(([-+0-9.eE]+) ", open(path).read(), re.M)]
    gauge = int(np.argmin(np.abs(np.array(xs) - xGauge)))
    d = np.loadtxt(path, ndmin=2)
    keep = t < d[0, 0] if t.size else np.zeros(0, bool)
    t, eta = np.concatenate([t[keep], d[:, 0]]), np.concatenate([eta[keep], d[:, 1 + gauge]])
xUsed = xs[gauge]

t0 = (ramp + xUsed / cg / period + 1) * period
sel = (t >= t0) & np.isfinite(eta)
ts, es = t[sel], eta[sel]
print(f"# waveHeightHistory: {os.path.abspath(case)}")
print(f"gauge at x = {xUsed:g} m, lambda = {wavelength:g} m, d = {depth:g} m, T = {period:.6g} s; "
      f"{t[-1] / period:.1f} periods in the table, waves from t0 = {t0:.4g} s ({t0 / period:.2f} T)")
if ts.size < 10:
    sys.exit("waveHeightHistory: the table ends before t0: run longer")

# Zero up-crossings of eta - mean, interpolated in time; a wave runs from one to the next.
e = es - es.mean()
up = np.nonzero((e[:-1] < 0) & (e[1:] >= 0))[0]
tc = ts[up] - e[up] * (ts[up + 1] - ts[up]) / (e[up + 1] - e[up])
H = np.array([es[a + 1:b + 1].max() - es[a + 1:b + 1].min() for a, b in zip(up[:-1], up[1:])])
tw = 0.5 * (tc[:-1] + tc[1:])          # the middle of each wave
Tw = np.diff(tc)
if H.size < 2:
    sys.exit("waveHeightHistory: fewer than 2 waves after t0")

print(f"\n{'wave':>4} {'t [s]':>9} {'t/T':>7} {'H [m]':>11} {'T_wave [s]':>10}")
for i, (a, h, p) in enumerate(zip(tw, H, Tw)):
    print(f"{i + 1:4d} {a:9.4f} {a / period:7.2f} {h:11.5g} {p:10.5g}")

print(f"\n{'block [T]':>12} {'waves':>5} {'mean H [m]':>11} {'H / first block':>15}")
blocks = []
b = 0
while t0 + b * 10 * period < tw[-1]:
    lo, hi = t0 + b * 10 * period, t0 + (b + 1) * 10 * period
    inside = (tw >= lo) & (tw < hi)
    if inside.any():
        blocks.append(H[inside].mean())
        print(f"{lo / period:5.1f}-{hi / period:5.1f} {int(inside.sum()):5d} {blocks[-1]:11.5g} "
              f"{blocks[-1] / blocks[0]:15.4f}")
    b += 1

# The steadiness asked of a long run: each 10-period mean from period 20 to the end of the
# record within 2 % of their common mean (full blocks only). A 10-wave mean of waves that
# scatter independently by std varies by std/sqrt(10): the floor under that figure.
inBlock = lambda p: (tw >= p * period) & (tw < (p + 10) * period)
starts = [p for p in range(20, int(tw[-1] / period) + 1, 10) if inBlock(p).sum() >= 9]   # 9 of 10 waves: full
if len(starts) >= 2:
    means = np.array([H[inBlock(p)].mean() for p in starts])
    dev = means / means.mean() - 1
    print(f"\nblocks of 10 periods from period 20 (to {starts[-1] + 10}): mean H / their mean")
    print("  " + " ".join(f"{p}-{p + 10}: {1 + d:.4f}" for p, d in zip(starts, dev)))
    print(f"  largest deviation {100 * np.abs(dev).max():.2f} % ({'within' if np.abs(dev).max() <= 0.02 else 'NOT within'} 2 %); "
          f"a 10-wave mean scatters by {100 * H[tw >= 20 * period].std() / H.mean() / np.sqrt(10):.2f} % (std/sqrt(10))")

slope = np.polyfit(tw, H, 1)[0]
trend = slope * 10 * period / H.mean()
steady = abs(trend) < 0.01
print(f"\nwaves {H.size}: mean H = {H.mean():.5g} m (std {H.std():.3g}), mean T = {Tw.mean():.5g} s "
      f"(f = {1 / Tw.mean():.5g} Hz)")
print(f"trend: dH/dt = {slope:.4g} m/s = {100 * trend:+.3f} % of mean H per 10 periods: "
      f"{'steady' if steady else 'NOT steady'} (|trend| < 1 % per 10 periods)")

# Fluid particles at the first and the last time.
try:
    from readParticles import read, times
except ImportError as err:
    print(f"\nfluid particles: not counted (no VTK reader: {err})")
    sys.exit(0)
names = times(case)
if not names:
    print("\nfluid particles: no time folder with particles.vtp")
else:
    n0 = int((read(case, names[0])["type"] == 0).sum())
    n1 = int((read(case, names[-1])["type"] == 0).sum())
    print(f"\nfluid particles: {n0} at t = {names[0]} s, {n1} at t = {names[-1]} s: "
          f"{'none lost' if n0 == n1 else f'{n0 - n1} LOST'}")
