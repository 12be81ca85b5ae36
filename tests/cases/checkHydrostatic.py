"""Check a hydrostatic tank time against still-water physics (see hydrostaticTank.sh)."""
import sys
import numpy as np
from readParticles import bottomPressure, read as readTime

case, first, time, depth = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
g, rho0 = 9.81, 1000.0


def read(t):
    return readTime(case, t)


# Masses are set by the solver at its start (rho dx^2): compare the first written time with the last.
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

m0 = start["mass"][start["type"] == 0].sum()
m1 = end["mass"][fluid].sum()
print(f"fluid mass {m1:.12g} kg/m, initial {m0:.12g}")
if fluid.sum() != (start["type"] == 0).sum() or abs(m1 - m0) > 1e-12 * m0:
    errors.append("fluid mass not conserved")

if errors:
    sys.exit("FAIL: " + "; ".join(errors))
print("OK")
