"""What the case checks and the tutorials' scripts read from a case besides its particles
(numpy only; readParticles.py reads the particles with VTK).

    from caseData import gravity, gaugeTables, waveNumber, waveProperty, firstHarmonic, phaseLine
    gravity(case)                    # |g| of constant/g
    waveProperty(case, "waveHeight") # an entry of constant/waveProperties as text (None if absent)
    regularWave(case)                # the regular wave's paddle: kind, d, H, omega, hinge height
    stillWaterLevel(header)          # the level eta is measured from, in a gauge table's header
    xs, data, header = gaugeTables(case, "gauges")
                                     # postProcessing/<function>/*/surfaceElevation.dat: the gauges' x,
                                     # the rows of every start time in time order, the first table's text
    waveNumber(omega, depth, g)      # k of omega^2 = g k tanh(k d), for a number or an array
    firstHarmonic(t, eta, omega, t0, t1)
                                     # amplitude a and phase p of a cos(omega t - p) over [t0, t1]
    phaseLine(x, phase)              # slope and value at x = 0 of a straight line through phase(x)
    caseArguments(__doc__)           # the scripts' argument parser: -h, -help and --help print
                                     # the script's docstring, options are single-dash words
"""
import argparse
import glob
import os
import re
import sys

import numpy as np


def caseArguments(doc):
    """An argparse parser for a tutorial script whose usage is its docstring DOC: the options
    are OpenFOAM's single-dash words (-window, -gauge), -h, -help and --help print DOC and
    exit 0, and an unknown option or a missing value exits 2 with argparse's message."""
    class Usage(argparse.Action):
        def __call__(self, parser, namespace, values, option_string=None):
            print(doc.strip("\n"))
            parser.exit(0)

    p = argparse.ArgumentParser(description=doc.split("\n")[0], add_help=False, allow_abbrev=False)
    p.add_argument("-h", "-help", "--help", action=Usage, nargs=0, help="print the usage")
    return p


def gravity(case):
    """|g| [m/s^2] of CASE/constant/g (its `value (gx gy gz);`); exits naming the file if absent."""
    path = os.path.join(case, "constant", "g")
    m = re.search(r"value\s*\(([^)]*)\)", open(path).read()) if os.path.isfile(path) else None
    if not m:
        sys.exit(f"no value (gx gy gz) in {path}")
    return float(np.linalg.norm([float(v) for v in m.group(1).split()]))


def waveProperty(case, key):
    """The text of the first `key value;` entry of CASE/constant/waveProperties (comments
    removed), or None if there is none; exits naming the file if it is absent."""
    path = os.path.join(case, "constant", "waveProperties")
    if not os.path.isfile(path):
        sys.exit(f"no {path}")
    text = re.sub(r"//.*", "", open(path).read())
    m = re.search(r"\b" + key + r"\s+([^;]+);", text)
    return m.group(1).strip() if m else None


def gaugeTables(case, function):
    """The waveGauges tables of one function object, joined over its start times (a restarted
    run writes one per start); exits naming the folder if there is none."""
    tables = sorted(glob.glob(os.path.join(case, "postProcessing", function, "*", "surfaceElevation.dat")),
                    key=lambda p: float(os.path.basename(os.path.dirname(p))))
    if not tables:
        sys.exit(f"no postProcessing/{function}/*/surfaceElevation.dat in {case}: run sphWaveFoam first")
    header = open(tables[0]).read()
    xs = [float(v) for v in re.findall(r"^# Gauge \d+ \(\s*([-+0-9.eE]+)", header, re.M)]
    data = np.concatenate([np.loadtxt(p, comments="#", ndmin=2) for p in tables])
    return xs, data[np.argsort(data[:, 0], kind="stable")], header


def regularWave(case):
    """The regular wave of CASE/constant/waveProperties: (kind, depth d, height H, omega, hinge
    height) with kind the wavemaker's type (flap or piston), omega from the wave period or from
    the wave length by the dispersion relation, the hinge height the flap's (0 for a piston).
    Exits naming the file for a wave model other than regular or a missing entry."""
    path = os.path.join(case, "constant", "waveProperties")
    text = re.sub(r"//.*", "", open(path).read()) if os.path.isfile(path) else ""
    if re.search(r"waveModel\s*\{", text) and not re.search(r"waveModel\s*\{[^}]*type\s+regular", text):
        sys.exit(f"{path}: only a regular wave is handled")
    values = {key: waveProperty(case, key) for key in ("type", "waterDepth", "waveHeight", "waveLength", "wavePeriod")}
    for key in ("type", "waterDepth", "waveHeight"):
        if values[key] is None:
            sys.exit(f"no {key} in {path}")
    d, H = float(values["waterDepth"]), float(values["waveHeight"])
    if values["waveLength"] is not None:
        k = 2 * np.pi / float(values["waveLength"])
        omega = np.sqrt(gravity(case) * k * np.tanh(k * d))
    elif values["wavePeriod"] is not None:
        omega = 2 * np.pi / float(values["wavePeriod"])
    else:
        sys.exit(f"no waveLength or wavePeriod in {path}")
    hinge = waveProperty(case, "hinge") if values["type"] == "flap" else None
    hingeZ = float(hinge.strip("()").split()[2]) if hinge else 0.0
    return values["type"], d, H, float(omega), hingeZ


def stillWaterLevel(header):
    """The still-water level of a waveGauges table (its header's `eta = z* - LEVEL`)."""
    m = re.search(r"eta = z\* - ([-+0-9.eE]+)", header)
    if not m:
        sys.exit("a gauge table without its 'eta = z* - level' header line")
    return float(m.group(1))


def waveNumber(omega, depth, g):
    """k of the linear dispersion relation omega^2 = g k tanh(k d), by Newton on x = k d
    from the larger of the deep- and shallow-water values (convergent from there)."""
    y = np.asarray(omega, dtype=float) ** 2 * depth / g
    x = np.maximum(y, np.sqrt(y))
    for _ in range(60):
        th = np.tanh(x)
        x = x - (x * th - y) / (th + x * (1 - th * th))
    return x / depth


def firstHarmonic(t, eta, omega, t0, t1):
    """The first harmonic at omega of the record eta(t) over [t0, t1] (NaN samples skipped): a
    least-squares fit of c + a cos(omega t - p); returns (a, p). A larger p: the crest passes
    later. Exits if fewer than 20 samples fall in the window."""
    t, eta = np.asarray(t, dtype=float), np.asarray(eta, dtype=float)
    sel = (t >= t0) & (t <= t1) & np.isfinite(eta)
    if sel.sum() < 20:
        sys.exit(f"fewer than 20 samples in the window {t0:g} .. {t1:g} s")
    M = np.c_[np.cos(omega * t[sel]), np.sin(omega * t[sel]), np.ones(sel.sum())]
    c = np.linalg.lstsq(M, eta[sel], rcond=None)[0]
    return float(np.hypot(c[0], c[1])), float(np.arctan2(c[1], c[0]))


def phaseLine(x, phase):
    """A straight line through the phases [rad, any branch: unwrapped here] at the positions x:
    (slope [rad/m], value at x = 0 [rad]). For a wave travelling as cos(omega t - k x), the
    phase against k_lin x has the slope k - k_lin."""
    x, phase = np.asarray(x, dtype=float), np.asarray(phase, dtype=float)
    order = np.argsort(x)
    slope, at0 = np.polyfit(x[order], np.unwrap(phase[order]), 1)
    return float(slope), float(at0)
