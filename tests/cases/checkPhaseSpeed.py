"""phaseSpeed.py (tutorials/flapWaveTank) on synthetic gauge tables of known wavenumber.

    checkPhaseSpeed.py SOURCE_DIR WORK_DIR

The default tutorial's tank (lambda = d = 0.25 m, H = 0.025 m) with the gauges of its
controlDict (2, 2.25 lambda, then a line from lambda to 4 lambda, 2 lambda written twice),
sampled at T/50 x 1.0013 (so that the samples slide along the wave), each gauge
eta = a(x) cos(w t - k x) + a2 cos(2 (w t - k x)) plus uniform noise of 1e-5 m, with
a(x) = 0.0125 (1 - 0.04 x/lambda):
  linear   k = k_lin: k / k_lin within 1e-3 of 1;
  slower   k = 1.05 k_lin (a wave 5 % slower): within 1e-3 of 1.05;
and in both 2 a1 / H within 1e-3 of 2 a(x)/H at each gauge up to 2.25 lambda. A 1e-3
error in k over the gauges' 1.25 lambda is 0.45 degrees of phase; the fit over 4 periods
of 200 samples with 1e-5 m of noise is two orders below that.
The window's Stokes line is checked too: for a1 = 0.0125 m, 1 / (1 + (k a1)^2 / 2).
"""
import os
import re
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from syntheticGauges import writeGaugeCase  # noqa: E402

src, work = sys.argv[1], sys.argv[2]
script = os.path.join(src, "tutorials", "flapWaveTank", "phaseSpeed.py")
g, lam, d, H = 9.81, 0.25, 0.25, 0.025
kLin = 2 * np.pi / lam
w = np.sqrt(g * kLin * np.tanh(kLin * d))
T = 2 * np.pi / w
gauges = [0.5, 0.5625] + [lam * (1 + 0.5 * i) for i in range(7)]
errors = []


def run(name, kRatio):
    case = os.path.join(work, name)
    rng = np.random.default_rng(7)
    t = np.arange(0, 13 * T, T / 50 * 1.0013)
    k = kRatio * kLin
    amp = lambda x: 0.5 * H * (1 - 0.04 * x / lam)
    cols = [amp(x) * np.cos(w * t - k * x) + 0.1 * amp(x) * np.cos(2 * (w * t - k * x))
            + rng.uniform(-1e-5, 1e-5, t.size) for x in gauges]
    writeGaugeCase(case, "wavemaker\n{\n    type flap;\n    waterDepth 0.25;\n    waveHeight 0.025;\n"
                   "    waveLength 0.25;\n}\n", gauges, t, cols)
    out = subprocess.run([sys.executable, script, case], capture_output=True, text=True)
    print(out.stdout, out.stderr)
    if out.returncode != 0:
        errors.append(f"{name}: phaseSpeed.py failed")
        return
    m = re.search(r"k / k_lin = ([0-9.]+) .*Stokes for a1 = ([0-9.e-]+) m: ([0-9.]+)", out.stdout)
    if not m:
        errors.append(f"{name}: no 'k / k_lin' line")
        return
    measured, a1, stokes = float(m.group(1)), float(m.group(2)), float(m.group(3))
    if abs(measured - kRatio) > 1e-3:
        errors.append(f"{name}: k / k_lin = {measured}, expected {kRatio}")
    if abs(stokes - 1 / (1 + 0.5 * (kLin * a1) ** 2)) > 1e-4:
        errors.append(f"{name}: Stokes line {stokes} for a1 = {a1}")
    rows = re.findall(r"^\| ([0-9.]+) \| [0-9.]+ \| ([0-9.]+) \|", out.stdout, re.M)
    if sorted(float(x) for x, _ in rows) != sorted(set(x for x in gauges if x <= 2.25 * lam)):
        errors.append(f"{name}: gauges {[x for x, _ in rows]}, expected those up to 2.25 lambda once each")
    for x, h in rows:
        if abs(float(h) - 2 * amp(float(x)) / H) > 1e-3:
            errors.append(f"{name}: 2 a1 / H = {h} at x = {x}, expected {2 * amp(float(x)) / H:.4f}")


run("linear", 1.0)
run("slower", 1.05)

# The options (caseData.caseArguments, shared by the tutorials' scripts): -help prints the
# docstring and succeeds; a misspelt option or a missing value fails, naming it, before
# any case is read; a good option is taken (the window moves the fit, not the wavenumber).
usage = subprocess.run([sys.executable, script, "-help"], capture_output=True, text=True)
if usage.returncode != 0 or "phaseSpeed.py [CASE] [-window T0 T1] [-xmax X]" not in usage.stdout:
    errors.append(f"-help: status {usage.returncode}, output {usage.stdout[:80]!r}")
for args, word in ((["-windw", "1", "2"], "-windw"), (["-window", "1"], "-window")):
    out = subprocess.run([sys.executable, script, os.path.join(work, "linear")] + args, capture_output=True, text=True)
    if out.returncode == 0 or word not in out.stderr:
        errors.append(f"{' '.join(args)}: status {out.returncode}, stderr {out.stderr.strip()[-120:]!r}")
out = subprocess.run([sys.executable, script, os.path.join(work, "linear"), "-window", str(6 * T), str(10 * T)],
                     capture_output=True, text=True)
m = re.search(r"k / k_lin = ([0-9.]+)", out.stdout)
if out.returncode != 0 or not m or abs(float(m.group(1)) - 1.0) > 1e-3:
    errors.append(f"-window 6T 10T: status {out.returncode}, {m.group(0) if m else 'no k / k_lin line'}")
for e in errors:
    print("FAIL:", e)
sys.exit(1 if errors else 0)
