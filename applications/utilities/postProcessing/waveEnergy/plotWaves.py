#!/usr/bin/python3
"""plotWaves.py: the plots of waveEnergy, from the CSV files it writes.

    /usr/bin/python3 plotWaves.py postProcessing/waveEnergy/<time>

reads elevation.csv (t, eta of the primary gauge), spectrum.csv (f, amplitude over the
analysis window), plotInfo.csv (window, wavelength, ...) and, when present, profile.csv
(fluid particles x/lambda, z/lambda, speed at one time inside the window), and writes
elevation.png, spectrum.png and profile.png (the paper's fig. 6) next to them.

For an irregular record (plotInfo.csv has mode,irregular) it reads elevation.csv and
spectrum.dat ('#' comments, columns f [Hz], S [m^2/Hz], S_target [m^2/Hz]) and, when
present, targetSpectrum.dat (f, S of the target at its own resolution), and writes
elevation.png and spectrum.png: the measured (Welch) and the target variance spectra.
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


def dat_columns(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            if line:
                rows.append([float(v) for v in line])
    return list(zip(*rows))


def plot_elevation(folder, meta, t0, t1):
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


def irregular(folder, meta):
    plot_elevation(folder, meta, float(meta["t0"]), float(meta["t1"]))
    f, S, St = dat_columns(os.path.join(folder, "spectrum.dat"))
    fp = float(meta["fp"])
    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    ax.plot(f, S, lw=1.0, label="measured (Welch), Hm0 = %.4g m" % float(meta["Hm0"]))
    target = os.path.join(folder, "targetSpectrum.dat")
    if os.path.exists(target):
        label = "target"
        if meta.get("targetHm0", "none") != "none":
            label += ", Hm0 = %.4g m" % float(meta["targetHm0"])
        ft, St = dat_columns(target)   # at its own resolution
        ax.plot(ft, St, lw=1.0, ls="--", color="black", label=label)
    ax.axvline(fp, color="grey", ls=":", lw=0.8)
    ax.set_xlim(0, min(max(f), 4 * fp))
    ax.set_xlabel("f [Hz]")
    ax.set_ylabel("S [m^2/Hz]")
    ax.set_title("Variance spectrum, gauge %s at x = %s m" % (meta["gauge"], meta["gaugeX"]))
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "spectrum.png"), dpi=120)
    plt.close(fig)


def main(folder):
    meta = info(os.path.join(folder, "plotInfo.csv"))
    if meta.get("mode") == "irregular":
        irregular(folder, meta)
        return
    t0, t1 = float(meta["t0"]), float(meta["t1"])
    lam = float(meta["wavelength"])
    plot_elevation(folder, meta, t0, t1)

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
