"""Check a dam-break run against experiment (see damBreak.sh).

    checkDamBreak.py CASE EXPERIMENTS_DIR END_TIME SOLVER_EXIT_CODE

(a) Surge front. At each Koshizuka & Oka (1996) time T <= 3 (before the front reaches the
    wall at Z = 4), the model's Z = x_front/L must lie in the band of the experiments widened
    by 0.3: [min - 0.3, max + 0.3] of Koshizuka & Oka and both Martin & Moyce (1952) n^2 = 2
    series, each interpolated linearly to that T where it covers it. Why this tolerance
    (fixed from the experimental data alone):
      - the experiments disagree with each other by more than their own precision: at
        T = 2.72 Koshizuka & Oka have Z = 3.00, Martin & Moyce 3.24 (a = 2.25 in) and 3.37
        (a = 1.125 in); the two Martin & Moyce series differ by about 0.1. A model that
        matches one series is thus up to 0.37 away from another: the band, not one series,
        is the reference.
      - the gate of the experiments opens in a finite time, the SPH column is released at
        once: the experimental front lags by about dT = 0.2 (the usual shift in SPH and VOF
        comparisons), i.e. 0.3 in Z at the front speed dZ/dT = 1.5 of T = 2-3.
    Halving gravity slows the front by sqrt(2) in T: in a scratch copy with g = 4.905 m/s^2
    the front was Z = 1.83, 2.13, 2.47 at T = 1.94, 2.32, 2.72, below the band - the check fails.
(b) Walls. No fluid particle outside the box 0 <= x <= 4L, 0 <= z <= 3L (wall surfaces) at
    any written time.
(c) No blow-up. sphWaveFoam exited with 0 and wrote END_TIME; every position, velocity and
    density is finite; the largest speed is below 2 x the Ritter front speed 2 sqrt(g 2L);
    the fluid ids at every time are those blockParticles wrote, each once.
(d) Weak compressibility. Every fluid density within 5 % of rho0: twice the largest dynamic
    (U^2/c0^2) and static (g 2L/c0^2) density change that the flow can cause in the Tait
    equation with the tutorial's c0 = 10 x 2.394 m/s, U the Ritter front speed; and the fluid
    volume sum m/rho within 1 % of the first written time's. With a third of that sound
    speed (a scratch copy) the densities reached 13 % and the volume changed by 1.5 %.
"""
import os
import sys

import numpy as np

from readParticles import read as readTime, times as timeNames

case, expDir, endTime, rc = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4])
L, g = 0.146, 9.81
Tmax, tolerance = 3.0, 0.3
ritter = 2 * np.sqrt(g * 2 * L)
errors = []
sys.stdout.reconfigure(line_buffering=True)


def readCsv(name):
    with open(os.path.join(expDir, name)) as f:
        return [line.strip().split(",") for line in f if line.strip() and not line.startswith("#")]


ko = np.array([[float(v) for v in r] for r in readCsv("koshizuka_oka_1996.csv")])
mmRows = readCsv("martin_moyce_1952_n2_2.csv")
mm = [np.array([[float(r[1]), float(r[2])] for r in mmRows if r[0] == s]) for s in dict.fromkeys(r[0] for r in mmRows)]


def read(t):
    return readTime(case, t)


times = timeNames(case)

# (c) the run itself
if rc != 0:
    errors.append(f"(c) sphWaveFoam exited with {rc}")
if abs(float(times[-1]) - endTime) > 1e-9:
    errors.append(f"(c) the last time written is {times[-1]}, not the end time {endTime:g}")

# (a) the front
front = os.path.join(case, "postProcessing", "front", "0", "surgeFront.dat")
d = np.loadtxt(front, ndmin=2)
T, Z = d[:, 0] * np.sqrt(2 * g / L), d[:, 1] / L
if not np.isfinite(Z).all():
    errors.append("(a) the front is NaN at some sample")
print(f"{'T':>6} {'Z K&O':>7} {'band':>15} {'Z SPH':>7}")
for te, ze in ko[ko[:, 0] <= Tmax]:
    if te > T[-1]:
        errors.append(f"(a) the run ended before T = {te}")
        break
    band = [ze] + [float(np.interp(te, s[:, 0], s[:, 1])) for s in mm if s[0, 0] <= te <= s[-1, 0]]
    lo, hi = min(band) - tolerance, max(band) + tolerance
    zm = float(np.interp(te, T, Z))
    ok = lo <= zm <= hi
    print(f"{te:6.3f} {ze:7.3f} [{lo:6.3f}, {hi:6.3f}] {zm:7.3f} {'' if ok else '<-- outside'}")
    if not ok:
        errors.append(f"(a) front Z = {zm:.3f} at T = {te} outside [{lo:.3f}, {hi:.3f}]")

# (b) walls and (c) fields, at every written time
# Densities are set by the solver at its start: the volume's reference is the first time it wrote.
start = read(times[1] if len(times) > 1 else times[0])
ids0 = np.sort(read(times[0])["id"][read(times[0])["type"] == 0])
n0, v0 = len(ids0), (start["mass"] / start["rho"])[start["type"] == 0].sum()
band = 2 * (ritter ** 2 + g * 2 * L) / 23.94 ** 2
vmax, outside, drho = 0.0, 0, 0.0
for t in times:
    a = read(t)
    f = a["type"] == 0
    x, z = a["x"][f, 0], a["x"][f, 2]
    u = np.hypot(a["velocity"][f, 0], a["velocity"][f, 2])
    if not (np.isfinite(x).all() and np.isfinite(z).all() and np.isfinite(u).all() and np.isfinite(a["rho"][f]).all()):
        errors.append(f"(c) a field is not finite at time {t}")
        continue
    out = (x < 0) | (x > 4 * L) | (z < 0) | (z > 3 * L)
    if out.any():
        outside += 1
        errors.append(f"(b) {int(out.sum())} fluid particles outside the box at time {t} "
                      f"(x in [{x.min():.4f}, {x.max():.4f}], z in [{z.min():.4f}, {z.max():.4f}])")
    vmax = max(vmax, u.max())
    ids = np.sort(a["id"][f])
    if ids.shape != ids0.shape or not (ids == ids0).all():
        errors.append(f"(c) the fluid particles at time {t} are not those of the start ({len(ids)} against {n0}, "
                      f"{len(ids) - len(np.unique(ids))} ids repeated)")
    if t != times[0]:
        drho = max(drho, np.abs(a["rho"][f] / 1000.0 - 1).max())
        v = (a["mass"][f] / a["rho"][f]).sum()
        if abs(v / v0 - 1) > 0.01:
            errors.append(f"(d) the fluid volume changed by {100 * (v / v0 - 1):+.2f} % at time {t}")
print(f"times checked {len(times)}, fluid particles {n0}, largest speed {vmax:.3f} m/s "
      f"(limit 2 x Ritter = {2 * ritter:.3f})")
if vmax > 2 * ritter:
    errors.append(f"(c) largest speed {vmax:.3f} m/s above 2 x the Ritter front speed")
print(f"largest |rho/rho0 - 1| {100 * drho:.2f} % (limit 2 (U^2 + g 2L)/c0^2 = {100 * band:.2f} %)")
if drho > band:
    errors.append(f"(d) a fluid density departs from rho0 by {100 * drho:.2f} %, beyond {100 * band:.2f} %")

if errors:
    sys.exit("FAIL: " + "; ".join(errors))
print("OK")
