"""Check a hydrostatic tank time against still-water physics (see hydrostaticTank.sh)."""
import sys
import numpy as np
from readParticles import bottomPressure, read as readTime, times

case, first, time, depth = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
g, rho0 = 9.81, 1000.0


def read(t):
    return readTime(case, t)


start, end = read(first), read(time)
fluid = end["type"] == 0
x, z = end["x"][fluid, 0], end["x"][fluid, 2]
speed = np.hypot(end["velocity"][fluid, 0], end["velocity"][fluid, 2])
errors = []

vmax, vlimit = speed.max(), 0.01 * np.sqrt(g * depth)
print(f"largest speed {vmax:.3e} m/s (limit 1 % of sqrt(g d) = {vlimit:.3e})")
if vmax > vlimit:
    errors.append("fluid is not at rest")

# Bottom row, away from the side walls' corners (3 dx).
p_sph, p_theory = bottomPressure(end, depth, rho0, g)
print(f"bottom pressure {p_sph:.1f} Pa, theory {p_theory:.1f} Pa ({100 * (p_sph / p_theory - 1):+.2f} %)")
if abs(p_sph / p_theory - 1) > 0.02:
    errors.append("bottom pressure off by more than 2 %")

if (z < 0).any() or (x < 0).any() or (x > 1.0).any():
    errors.append(f"{int(((z < 0) | (x < 0) | (x > 1)).sum())} fluid particles crossed a wall")

# Particles kept: the fluid ids of every written time are those blockParticles wrote, each once.
ids0 = np.sort(readTime(case, "0")["id"][readTime(case, "0")["type"] == 0])
for t in times(case):
    a = read(t)
    ids = np.sort(a["id"][a["type"] == 0])
    if ids.shape != ids0.shape or not (ids == ids0).all():
        errors.append(f"fluid particles at time {t} are not those of the start ({len(ids)} against {len(ids0)}, "
                      f"{len(np.setxor1d(ids, ids0))} ids differ, {len(ids) - len(np.unique(ids))} repeated)")

# The column's weight and level from its pressure: a least-squares fit p = rho g (d_eff - z) over
# the fluid 3 dx away from the side walls; rho g within 1 % of rho0 g (a wrong g or equation of
# state), d_eff within dx/4 of d (a column that lost or gained volume), and the mean pressure of
# each row of particles within 3 % of rho0 g d of rho0 g (d - z).
dx = end["dx"]
inner = (x > 3 * dx) & (x < x.max() - 3 * dx)
p = end["p"][fluid]
(pd, slope), *_ = np.linalg.lstsq(np.column_stack([np.ones(inner.sum()), -z[inner]]), p[inner], rcond=None)
dEff = pd / slope
print(f"pressure fit: rho g = {slope:.1f} N/m^3 ({100 * (slope / (rho0 * g) - 1):+.2f} % of rho0 g), "
      f"level d_eff = {dEff:.5f} m ({(dEff - depth) / dx:+.3f} dx from d)")
if abs(slope / (rho0 * g) - 1) > 0.01:
    errors.append(f"the pressure gradient {slope:.1f} N/m^3 is not within 1 % of rho0 g = {rho0 * g:.1f}")
if abs(dEff - depth) > 0.25 * dx:
    errors.append(f"the hydrostatic level {dEff:.5f} m is more than dx/4 from d = {depth} m")
rows = np.round((z - 0.5 * dx) / dx).astype(int)
worst = max(abs(p[inner & (rows == r)].mean() - rho0 * g * (depth - z[inner & (rows == r)].mean()))
            for r in np.unique(rows[inner])) / (rho0 * g * depth)
print(f"largest row-mean pressure error {100 * worst:.2f} % of rho0 g d (limit 3 %)")
if worst > 0.03:
    errors.append(f"a row's mean pressure is off rho0 g (d - z) by {100 * worst:.2f} % of rho0 g d")

# Volume: sum m/rho of the fluid keeps the first written time's within 0.1 % (a density that drifts
# moves the still-water level; 0.1 % of the volume is 0.05 dx of level here).
v0, v1 = (a["mass"][a["type"] == 0] / a["rho"][a["type"] == 0] for a in (start, end))
print(f"fluid volume {v1.sum():.6g} m^2/m, at time {first} {v0.sum():.6g} ({100 * (v1.sum() / v0.sum() - 1):+.4f} %)")
if abs(v1.sum() / v0.sum() - 1) > 1e-3:
    errors.append("the fluid volume sum m/rho changed by more than 0.1 %")

if errors:
    sys.exit("FAIL: " + "; ".join(errors))
print("OK")
