#!/usr/bin/python3
"""plotWaves.py: the plots of waveEnergy, from the CSV files it writes.

    /usr/bin/python3 plotWaves.py postProcessing/waveEnergy/<time>

reads elevation.csv (t, eta of the primary gauge), spectrum.csv (f, amplitude over the
analysis window), plotInfo.csv (window, wavelength, ...) and, when present, profile.csv
(fluid particles x/lambda, z/lambda, speed at one time inside the window), and writes
elevation.png, spectrum.png and profile.png (the paper's fig. 6) next to them.
Needs matplotlib (Debian python3-matplotlib, installed by etc/installDependencies);
uses the Agg backend, so no display is needed.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def columns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    return {name: [float(r[i]) for r in data] for i, name in enumerate(header)}


def info(path):
    with open(path, newline="") as f:
        return {row[0]: row[1] for row in list(csv.reader(f))[1:]}


def main(folder):
    meta = info(os.path.join(folder, "plotInfo.csv"))
    t0, t1 = float(meta["t0"]), float(meta["t1"])
    lam = float(meta["wavelength"])

    e = columns(os.path.join(folder, "elevation.csv"))
    fig, ax = plt.subplots(figsize=(9, 3.5))
    ax.plot(e["t"], e["eta"], lw=0.8, color="tab:blue")
    ax.axvspan(t0, t1, color="tab:orange", alpha=0.2, label="analysis window %.3g .. %.3g s" % (t0, t1))
    ax.set_xlabel("t [s]")
    ax.set_ylabel("eta [m]")
    ax.set_title("Surface elevation, gauge %s at x = %s m" % (meta["gauge"], meta["gaugeX"]))
    ax.legend(loc="upper left")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "elevation.png"), dpi=120)
    plt.close(fig)

    s = columns(os.path.join(folder, "spectrum.csv"))
    f1 = float(meta["frequency"])
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(s["f"], s["amplitude"], lw=0.9)
    for n in (1, 2, 3):
        ax.axvline(n * f1, color="grey", ls=":", lw=0.8)
    ax.set_xlim(0, min(max(s["f"]), 5 * f1))
    ax.set_xlabel("f [Hz]")
    ax.set_ylabel("amplitude [m]")
    ax.set_title("Amplitude spectrum in the window (f1 = %.4g Hz)" % f1)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "spectrum.png"), dpi=120)
    plt.close(fig)

    profile = os.path.join(folder, "profile.csv")
    if os.path.exists(profile):
        p = columns(profile)
        fig, ax = plt.subplots(figsize=(10, 3.2))
        sc = ax.scatter(p["xOverLambda"], p["zOverLambda"], c=p["speed"], s=1.5, cmap="viridis", linewidths=0)
        fig.colorbar(sc, ax=ax, label="|v| [m/s]")
        xg = float(meta["gaugeX"]) / lam
        ax.axvspan(xg - 0.5, xg + 0.5, color="tab:red", alpha=0.08, label="energy window x_g +- lambda/2")
        ax.axvline(xg, color="tab:red", lw=0.8)
        ax.set_aspect("equal")
        ax.set_xlabel("x / lambda")
        ax.set_ylabel("z / lambda")
        ax.set_title("Fluid particles at t = %s s" % meta["profileTime"])
        ax.legend(loc="lower left", fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "profile.png"), dpi=150)
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
