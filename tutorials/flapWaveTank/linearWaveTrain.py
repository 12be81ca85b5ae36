"""The linear wave train of a case's paddle at its gauges: what linear theory gives in the
same windows, front and ramp included.

    linearWaveTrain.py CASE [-o OUT]

The paddle signal of constant/waveProperties (a regular flap or piston wave, its ramp: tanh
or cosine over `duration` periods, or none) is Fourier transformed; each frequency omega
makes a progressive wave of the linear transfer function H/S(k d) (physics.md eq. 20 for
the flap with its hinge; Biesel's 2 (cosh 2kd - 1)/(sinh 2kd + 2kd) for the piston),
normalised to the target H at the paddle's frequency, with k from omega^2 = g k tanh kd,
travelling as exp(i(omega t - k x)) (no evanescent modes: the gauges are a wavelength or
more from the paddle; no reflection: the beach is not modelled). The signal runs 150
periods, ramps down over 50 and is followed by 200 of silence, so the transform's period
folds nothing back into the record. The result, sampled at the times and gauges of
CASE/postProcessing/gauges/*/surfaceElevation.dat, is written to OUT (default CASE/linear)
as a case of its own (constant/ and system/ copied), and waveEnergy is run on it when it is
on the PATH. If CASE has its own waveEnergy result, each gauge's H is printed against the
linear train's in the same window: H_SPH / H_linear separates the numerics from what the
window and the wave train's front do to the height (a gauge far down the tank may be read
before its wave has grown to full height); and the phase of the first harmonic at the
paddle's frequency against the linear train's in the same window, its slope along the tank
to 3 wavelengths (the SPH phase speed against linear theory's, beside Stokes' amplitude
dispersion (k a)^2/2) and its value extrapolated to the paddle (the lead the generation gives).
"""
import csv
import os
import re
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "cases"))
from caseData import caseArguments, firstHarmonic, gaugeTables, gravity, phaseLine, regularWave, waveNumber  # noqa: E402

p = caseArguments(__doc__)
p.add_argument("case")
p.add_argument("-o", dest="out")
a = p.parse_args()
case = a.case
out = a.out or os.path.join(case, "linear")
xs, table, text = gaugeTables(case, "gauges")
head = [line for line in text.splitlines() if line.startswith("#")]
ts = table[:, 0]

wp = re.sub(r"//.*", "", open(os.path.join(case, "constant", "waveProperties")).read())


g = gravity(case)
kind, d, H, w0, hingeZ = regularWave(case)
T = 2 * np.pi / w0
k0 = float(waveNumber(w0, d, g))
ramp = re.search(r"ramp\s*\{([^}]*)\}", wp)
rampType = re.search(r"type\s+(\w+)", ramp.group(1)).group(1) if ramp else "tanh"
rampPeriods = float(re.search(r"duration\s+([0-9.eE+-]+)", ramp.group(1)).group(1)) if ramp and "duration" in ramp.group(1) else 2.0
q = hingeZ / d


def transfer(k):
    x = k * d
    if kind == "piston":
        return 2 * (np.cosh(2 * x) - 1) / (np.sinh(2 * x) + 2 * x)
    if kind != "flap":
        sys.exit(f"linearWaveTrain: wavemaker type {kind}: only flap and piston are handled")
    m = x * (1 - q)
    r = np.cosh(q * x) / np.cosh(x) - 1
    return 2 * np.tanh(x) * (m * np.tanh(x) + r) / (m * (np.tanh(x) + x / np.cosh(x) ** 2))


dt = T / 400
N = 400 * 400
t = np.arange(N) * dt
D = rampPeriods * T
if rampType == "tanh":
    R = np.tanh(3 * t / D)
elif rampType == "cosine":
    R = np.where(t < D, 0.5 * (1 - np.cos(np.pi * np.minimum(t, D) / D)), 1.0)
else:
    R = np.ones_like(t)
R = R * 0.5 * (1 + np.cos(np.pi * np.clip((t - 150 * T) / (50 * T), 0, 1))) * (t < 200 * T)
S = np.fft.rfft(R * np.sin(w0 * t))
w = 2 * np.pi * np.fft.rfftfreq(N, dt)
band = (w > 0) & (w < 5 * w0)
k = np.zeros_like(w)
k[band] = waveNumber(w[band], d, g)
tr = np.zeros_like(w)
tr[band] = transfer(k[band]) / transfer(waveNumber(w0, d, g))
cols = [np.interp(ts, t, np.fft.irfft(1j * tr * S * np.exp(-1j * k * x), N) * H / 2) for x in xs]

os.makedirs(os.path.join(out, "postProcessing", "gauges", "0"), exist_ok=True)
os.makedirs(os.path.join(out, "0"), exist_ok=True)
for sub in ("constant", "system"):
    shutil.rmtree(os.path.join(out, sub), ignore_errors=True)
    shutil.copytree(os.path.join(case, sub), os.path.join(out, sub))
dst = os.path.join(out, "postProcessing", "gauges", "0", "surfaceElevation.dat")
with open(dst + ".tmp", "w") as f:
    f.write("\n".join(head) + "\n")
    for i, tt in enumerate(ts):
        f.write(f"{tt:.10g} " + " ".join(f"{c[i]:.8e}" for c in cols) + "\n")
os.replace(dst + ".tmp", dst)
print(f"linearWaveTrain: {kind}, d = {d:g} m, H = {H:g} m, T = {T:.6g} s, ramp {rampType} {rampPeriods:g} periods; "
      f"{len(xs)} gauges, {len(ts)} samples -> {dst}")

if shutil.which("waveEnergy"):
    with open(os.path.join(out, "log.waveEnergy"), "w") as log:
        rc = subprocess.call(["waveEnergy", "-case", out], stdout=log, stderr=subprocess.STDOUT)
    if rc != 0:
        sys.exit(f"linearWaveTrain: waveEnergy failed on {out}: see {out}/log.waveEnergy")
    mine = os.path.join(case, "postProcessing", "waveEnergy", "0", "decay.csv")
    lin = list(csv.DictReader(open(os.path.join(out, "postProcessing", "waveEnergy", "0", "decay.csv"))))
    sph = list(csv.DictReader(open(mine))) if os.path.isfile(mine) else None
    def harmonic(t0, t1, column):
        """The first harmonic at the paddle's frequency over [t0, t1]: (a, p) of a cos(w0 t - p)."""
        return firstHarmonic(ts, column, w0, t0, t1)

    print("  x [m]   window [s]        H_linear/H_target" +
          ("   H_SPH/H_target   H_SPH/H_linear   phase SPH - linear [deg]" if sph else ""))
    phases = {}
    for n, r in enumerate(lin):
        line = f"  {float(r['x']):6.4g}  {float(r['t0']):6.3f} .. {float(r['t1']):6.3f}   {float(r['H']) / H:.4f}"
        if sph and n < len(sph) and sph[n]["x"] == r["x"]:
            x = float(r["x"])
            j = int(np.argmin(np.abs(np.array(xs) - x)))
            aS, pS = harmonic(float(sph[n]["t0"]), float(sph[n]["t1"]), table[:, 1 + j])
            aL, pL = harmonic(float(sph[n]["t0"]), float(sph[n]["t1"]), cols[j])
            dp = np.degrees(np.angle(np.exp(1j * (pS - pL))))
            phases.setdefault(x, (dp, aS))
            line += f"           {float(sph[n]['H']) / H:.4f}           {float(sph[n]['H']) / float(r['H']):.4f}           {dp:+7.2f}"
        print(line)
    # The phase along the tank, to 3 wavelengths (beyond, the beach's reflection): its slope
    # is the SPH wave's phase speed against linear theory's, to be read against Stokes'
    # amplitude dispersion c = c0 (1 + (k a)^2 / 2) (deep water, a the first harmonic);
    # its value at x = 0 the lead the paddle gives the wave.
    near = sorted(x for x in phases if x <= 3 * 2 * np.pi / k0 + 1e-9)
    if len(near) >= 3:
        X = np.array(near)
        slope, at0 = np.degrees(phaseLine(X, np.radians([phases[x][0] for x in near])))
        a = np.mean([phases[x][1] for x in near])
        print(f"phase: the SPH wave leads linear theory by {-phases[near[0]][0]:.1f} deg at x = {near[0]:g} m "
              f"({near[0] * k0 / (2 * np.pi):.3g} lambda); from there to {near[-1]:g} m it travels "
              f"{-100 * np.radians(slope) / k0:+.2f} % faster (Stokes' (k a)^2/2 = {50 * (k0 * a) ** 2:.2f} % for its "
              f"first harmonic a = {a:.4g} m); extrapolated to the paddle, a lead of {-at0:.1f} deg "
              f"({-np.radians(at0) / k0 * 1e3:.2f} mm of x)")
