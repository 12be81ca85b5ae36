"""Check a flap-tank run against linear theory, computed here from the case's dictionaries
(see flapFrequency.sh).

    checkFlapWaves.py CASE TABLE1_CSV

(a) Frequency: the gauge's measured frequency (waveEnergy's harmonic fit) within 1 % of
    the flap's, f = omega / 2 pi with omega^2 = g k tanh(k d), k = 2 pi / lambda (the
    dispersion relation solved here, not read from waveEnergy).
(b) Stroke: the flap's angle amplitude theta0, fitted to the angle of its particles at
    every written time after the ramp (theta = A sin(omega t) + B cos(omega t), least
    squares, theta0 = |(A, B)|), within 1 % of the bottom-hinged flap's linear theory
    for the target H (physics.md eq. 20, s = S/2 of strokeConvention linearTheory):
        H/S = 4 (sinh kd / kd) (kd sinh kd - cosh kd + 1) / (sinh 2kd + 2kd),
        theta0 = atan(S / (2 d)).
    A stroke of zero, or the doubled one of strokeConvention paper, fails here.
(c) Height: H at the gauge between 0.55 and 1.10 of the target. Why these bounds: the
    default tutorial (lambda/25) gives 0.63 of the target (-37 %, README "Speed against
    error"), and finer resolution brings H closer to it, never above it by more than the
    Stokes crest-trough asymmetry (a few %); a still flap gives H = 0, and the doubled
    stroke of strokeConvention paper breaks its waves (0.42 of the target at lambda/15).
"""
import math
import re
import sys

import numpy as np

from readParticles import read, times

case, tablePath = sys.argv[1], sys.argv[2]
g = 9.81
errors = []


def entry(path, key):
    m = re.search(r"^\s*" + key + r"\s+([-+0-9.eE]+)\s*;", open(path).read(), re.M)
    if not m:
        sys.exit(f"FAIL: no {key} in {path}")
    return float(m.group(1))


waveProps = f"{case}/constant/waveProperties"
H, lam, d = entry(waveProps, "waveHeight"), entry(waveProps, "waveLength"), entry(waveProps, "waterDepth")
rampPeriods = float(re.search(r"ramp\s*\{[^}]*\bduration\s+([-+0-9.eE]+)\s*;", open(waveProps).read()).group(1))
k = 2 * math.pi / lam
omega = math.sqrt(g * k * math.tanh(k * d))
f, T = omega / (2 * math.pi), 2 * math.pi / omega

table = {}
try:
    lines = open(tablePath).read().splitlines()[1:]
except OSError as e:
    errors.append(f"(a, c) no waveEnergy table: {e}")
    lines = []
for line in lines:
    key, theory, sph, _ = (line.split(",") + ["", "", ""])[:4]
    table[key] = float(sph) if sph else math.nan

# (a) frequency
fm = table.get("frequency_Hz", math.nan)
print(f"frequency {fm:.5f} Hz, dispersion relation {f:.5f} Hz ({100 * (fm / f - 1):+.2f} %)")
if not abs(fm / f - 1) <= 0.01:
    errors.append(f"(a) frequency {fm} Hz not within 1 % of the dispersion relation's {f:.5f} Hz")

# (b) the flap's angle from its particles: theta = angle of r relative to r0 about the hinge (0, 0)
kd = k * d
transfer = 4 * (math.sinh(kd) / kd) * (kd * math.sinh(kd) - math.cosh(kd) + 1) / (math.sinh(2 * kd) + 2 * kd)
theta0 = math.atan(H / transfer / (2 * d))
ts, angles = [], []
for t in times(case):
    if float(t) < (rampPeriods + 1) * T:
        continue
    a = read(case, t)
    body = a["type"] == 2
    xb, zb, xb0, zb0 = a["x"][body, 0], a["x"][body, 2], a["x0"][body], a["z0"][body]
    ts.append(float(t))
    angles.append(np.median(np.arctan2(xb0 * zb - zb0 * xb, xb0 * xb + zb0 * zb)))
if len(ts) < 8:
    errors.append(f"(b) only {len(ts)} written times after the ramp: cannot fit the flap's angle")
    theta0m = math.nan
else:
    ts = np.array(ts)
    M = np.column_stack([np.sin(omega * ts), np.cos(omega * ts)])
    (A, B), *_ = np.linalg.lstsq(M, np.array(angles), rcond=None)
    theta0m = math.hypot(A, B)
print(f"flap theta0 {math.degrees(theta0m):.4f} deg from {len(ts)} times, linear theory "
      f"{math.degrees(theta0):.4f} deg for H = {H} m (H/S = {transfer:.5f})")
if not abs(theta0m / theta0 - 1) <= 0.01:
    errors.append(f"(b) the flap's amplitude {math.degrees(theta0m):.4f} deg is not within 1 % of linear "
                  f"theory's {math.degrees(theta0):.4f} deg")

# (c) height
Hm = table.get("waveHeight_m", math.nan)
print(f"H at the gauge {Hm:.5f} m, target {H} m (ratio {Hm / H:.3f}, allowed 0.55 .. 1.10)")
if not 0.55 <= Hm / H <= 1.10:
    errors.append(f"(c) H = {Hm} m is not within 0.55 .. 1.10 of the target {H} m")

if errors:
    sys.exit("FAIL: " + "; ".join(errors))
print("OK")
