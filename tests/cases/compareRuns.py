"""Compare two particle files of the same case particle by particle (matched by id).

    compareRuns.py A.vtp B.vtp identical            # every array equal, bit for bit
    compareRuns.py A.vtp B.vtp differ PMIN PMAX XMAX
        # over the fluid: the largest pressure difference between PMIN and PMAX times rho0 g d
        # (d the still-water depth, the top fluid z + dx/2), the largest position difference
        # below XMAX dx
    compareRuns.py A.vtp B.vtp massRatio LO HI
        # B's top-row fluid mass over its interior mass (rows below 4 dx from the surface) in [LO, HI]
Prints the differences either way; exits 1 when the condition fails.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from readParticles import read  # noqa: E402

fa, fb, mode = sys.argv[1], sys.argv[2], sys.argv[3]
a, b = (read(os.path.dirname(os.path.dirname(f)) or ".", os.path.basename(os.path.dirname(f))) for f in (fa, fb))
oa, ob = np.argsort(a["id"]), np.argsort(b["id"])
if not (a["id"][oa] == b["id"][ob]).all():
    sys.exit("FAIL: the two runs do not hold the same particles")
dx = a["dx"]
fluid = a["type"][oa] == 0
depth = a["x"][oa][fluid, 2].max() + dx / 2
scale = 1000.0 * 9.81 * depth
dX = np.abs(a["x"][oa][fluid] - b["x"][ob][fluid]).max() / dx
dU = np.abs(a["velocity"][oa][fluid] - b["velocity"][ob][fluid]).max()
dP = np.abs(a["p"][oa][fluid] - b["p"][ob][fluid]).max() / scale
dPwall = np.abs(a["p"][oa][~fluid] - b["p"][ob][~fluid]).max() / scale
changed = (a["x"][oa] != b["x"][ob]).any(axis=1) | (a["velocity"][oa] != b["velocity"][ob]).any(axis=1) \
    | (a["p"][oa] != b["p"][ob]) | (a["rho"][oa] != b["rho"][ob]) | (a["mass"][oa] != b["mass"][ob])
print(f"  fluid: max |dx| {dX:.3e} dx, max |du| {dU:.3e} m/s, max |dp| {dP:.3e} rho0 g d; walls and body: "
      f"max |dp| {dPwall:.3e} rho0 g d; "
      f"{int(changed.sum())} of {len(changed)} particles differ")
if mode == "identical":
    sys.exit(0 if not changed.any() else 1)
if mode == "differ":
    pmin, pmax, xmax = (float(v) for v in sys.argv[4:7])
    sys.exit(0 if pmin <= dP <= pmax and dX <= xmax else 1)
if mode == "massRatio":
    lo, hi = float(sys.argv[4]), float(sys.argv[5])
    f = b["type"] == 0
    z, m, x = b["x"][f, 2], b["mass"][f], b["x"][f, 0]
    inner = (x > 4 * dx) & (x < 4.5 * depth)
    top = inner & (z > depth - dx)
    interior = inner & (z < depth - 4 * dx) & (z > 4 * dx)
    ratio = m[top].mean() / m[interior].mean()
    print(f"  top-row mass / interior mass {ratio:.4f} (allowed {lo} .. {hi})")
    sys.exit(0 if lo <= ratio <= hi else 1)
sys.exit(f"compareRuns.py: unknown mode {mode}")
