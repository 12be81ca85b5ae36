"""Dam-break surge front against experiment (see Allrun).

    plotFront.py [CASE]

Reads CASE/postProcessing/front/0/surgeFront.dat, plots Z = x_front/L against
T = t sqrt(2 g / L) with Koshizuka & Oka (1996) and both Martin & Moyce (1952) n^2 = 2
series (experiments/*.csv) to CASE/front.png, and prints the model's Z at each
experimental T up to the end of the run (before the front reaches the far wall, Z < 4)
with the RMS difference.
"""
import csv
import os
import sys

import numpy as np

L, g, tank = 0.146, 9.81, 4.0   # column width [m], gravity [m/s^2], tank length / L
here = os.path.dirname(os.path.abspath(__file__))
case = sys.argv[1] if len(sys.argv) > 1 else "."


def readCsv(name):
    with open(os.path.join(here, "experiments", name)) as f:
        return [row for row in csv.reader(line for line in f if not line.startswith("#"))]


def experiments():
    """{label: (T, Z)} of the three series."""
    sets = {"Koshizuka & Oka (1996)": np.array([[float(v) for v in r] for r in readCsv("koshizuka_oka_1996.csv")])}
    mm = readCsv("martin_moyce_1952_n2_2.csv")
    for s in dict.fromkeys(r[0] for r in mm):
        sets[f"Martin & Moyce (1952), {s}"] = np.array([[float(r[1]), float(r[2])] for r in mm if r[0] == s])
    return {k: (v[:, 0], v[:, 1]) for k, v in sets.items()}


def model(case):
    d = np.loadtxt(os.path.join(case, "postProcessing", "front", "0", "surgeFront.dat"), ndmin=2)
    d = d[np.isfinite(d[:, 1])]
    return d[:, 0] * np.sqrt(2 * g / L), d[:, 1] / L


def compare(T, Z, exp):
    """Rows (series, T, Z_exp, Z_model) for the experimental T within the run, before the wall."""
    rows = []
    for name, (Te, Ze) in exp.items():
        for te, ze in zip(Te, Ze):
            if te <= T[-1] and ze < tank:
                rows.append((name, te, ze, float(np.interp(te, T, Z))))
    return rows


def main():
    T, Z = model(case)
    exp = experiments()
    rows = compare(T, Z, exp)
    print(f"{'series':<34} {'T':>6} {'Z exp':>7} {'Z SPH':>7} {'diff':>7}")
    for name, te, ze, zm in rows:
        print(f"{name:<34} {te:6.3f} {ze:7.3f} {zm:7.3f} {zm - ze:+7.3f}")
    for name in exp:
        d = np.array([zm - ze for n, _, ze, zm in rows if n == name])
        if d.size:
            print(f"RMS {name}: {np.sqrt(np.mean(d**2)):.3f} ({d.size} points)")
    d = np.array([zm - ze for _, _, ze, zm in rows])
    print(f"RMS all: {np.sqrt(np.mean(d**2)):.3f} ({d.size} points)")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(T, Z, "k-", label="sphWaveFoam")
    for (name, (Te, Ze)), m in zip(exp.items(), ("o", "s", "^")):
        ax.plot(Te, Ze, m, mfc="none", label=name)
    ax.axhline(tank, color="grey", lw=0.8, ls=":")
    ax.set_xlim(0, max(3.6, T[-1]))
    ax.set_ylim(0.8, tank + 0.5)
    ax.set_xlabel(r"$T = t\sqrt{2g/L}$")
    ax.set_ylabel(r"$Z = x_{front}/L$")
    ax.set_title(r"Dam break, $n^2 = 2$: surge front")
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(case, "front.png"), dpi=120)
    print(f"plot: {os.path.join(case, 'front.png')}")


if __name__ == "__main__":
    main()
