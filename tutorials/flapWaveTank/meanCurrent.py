"""The mean current of a flap-tank case: the fluid particles' horizontal velocity averaged
over each whole wave period of written times, by height band.

    meanCurrent.py [CASE] [-x X0 X1] [-every N] [-bound U]

Over X0 < x < X1 (default lambda to 3 lambda) and three bands (the lower 40 % of the depth,
40-72 %, and 72-90 %: below the troughs at H/lambda 0.1), each line is one period's mean,
every N periods (default 2). In a closed tank the mean flow below the troughs is the return
current of the waves' Stokes transport, uniform and steady (g H^2 / (8 c d) for deep water);
a current that grows period after period, or turns over the depth, is the scheme's
(docs/validation.md, "The high-pass continuity correction"). With -bound U [m/s] the script
exits 1 when a band's mean over the last period exceeds U in size.
"""
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "tests", "cases"))
from caseData import caseArguments, regularWave, waveProperty  # noqa: E402
from readParticles import read, times  # noqa: E402


def main(argv):
    p = caseArguments(__doc__)
    p.add_argument("case", nargs="?", default=".")
    p.add_argument("-x", type=float, nargs=2, metavar=("X0", "X1"), dest="xr")
    p.add_argument("-every", type=int, default=2, metavar="N")
    p.add_argument("-bound", type=float, metavar="U")
    a = p.parse_args(argv)
    case, xr, every, bound = a.case, a.xr, a.every, a.bound
    _, d, H, omega, _ = regularWave(case)
    L = waveProperty(case, "waveLength")
    period = 2 * np.pi / omega
    L = float(L) if L is not None else None
    x0, x1 = xr if xr else (L, 3 * L)
    names = [t for t in times(case) if float(t) > 0]
    if len(names) < 2:
        sys.exit(f"{case}: fewer than two written times")
    interval = float(names[1]) - float(names[0])
    perPeriod = max(1, int(round(period / interval)))
    bands = [(0.0, 0.4 * d), (0.4 * d, 0.72 * d), (0.72 * d, 0.9 * d)]
    print(f"# {case}: mean u [mm/s] over {perPeriod} writes (one period, {period:.4g} s), {x0:g} < x < {x1:g} m")
    print("# t [s]   " + "  ".join(f"z {a:.3g}-{b:.3g} m" for a, b in bands))
    last = None
    for start in range(0, len(names) - perPeriod + 1, every * perPeriod):
        sums = np.zeros(len(bands))
        for t in names[start:start + perPeriod]:
            a = read(case, t)
            x, z, u = a["x"][:, 0], a["x"][:, 2], a["velocity"][:, 0]
            fluid = (a["type"] == 0) & (x > x0) & (x < x1)
            sums += [u[fluid & (z >= lo) & (z < hi)].mean() for lo, hi in bands]
        last = sums / perPeriod
        print(f"{float(names[start]):7.3f}   " + "  ".join(f"{1e3 * m:+14.2f}" for m in last))
    if bound is not None and last is not None:
        worst = float(np.max(np.abs(last)))
        print(f"largest band mean in the last period: {1e3 * worst:.2f} mm/s (bound {1e3 * bound:g} mm/s)")
        return 0 if worst <= bound else 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
