"""The paddle's near field: the SPH first harmonic at gauges near the paddle against linear
wavemaker theory with its evanescent modes, and the split of the SPH field into its
progressive wave and those modes.

    nearField.py CASE [-function NAME] [-window T0 T1] [-modes N]

For a regular wave of constant/waveProperties (flap with its hinge, or piston), linear theory
(Dean & Dalrymple 1991, ch. 6; physics.md eq. 20 for the progressive part): the paddle's
displacement X(z) sin(omega t), X the flap's linear profile (zero at the hinge) or the
piston's constant one, is expanded in the progressive mode cosh k (z + d) and the evanescent
modes cos kappa_n (z + d), omega^2 = -g kappa_n tan kappa_n d (n = 1..N, 200 by default),
each coefficient by orthogonality; the surface elevation is the progressive wave, in phase
with the paddle's velocity, plus the modes, in phase with its displacement and decaying as
exp(-kappa_n x), scaled so that the progressive wave's height is the target H (the stroke
the wavemaker sets is linear theory's). The SPH record is postProcessing/NAME/*/
surfaceElevation.dat (default NAME: gauges), its first harmonic at the paddle's frequency
fitted over the window (default 4 T to the record's end, at most 12 T). Prints per gauge
|linear| / (H/2), SPH / linear and the SPH phase's lead on linear theory; then a least-squares
fit of the SPH field at the gauges from lambda/8 to 1.5 lambda as one progressive wave and the
first two modes (their kappa from linear theory): the progressive wave's height against the
target and its phase against the paddle's velocity, done for linear theory's own field too.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "cases"))
from caseData import caseArguments, firstHarmonic, gaugeTables, gravity, regularWave, waveNumber  # noqa: E402


def evanescentWaveNumbers(omega, d, g, n):
    """kappa_1..kappa_n of omega^2 = -g kappa tan(kappa d), the n-th in ((n - 1/2) pi, n pi) / d,
    by bisection (vectorised over the modes)."""
    y = omega * omega * d / g
    lo = (np.arange(1, n + 1) - 0.5) * np.pi + 1e-12
    hi = np.arange(1, n + 1) * np.pi - 1e-12
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        f = y + mid * np.tan(mid)       # rises from -inf at lo to y > 0 at hi
        lo, hi = np.where(f < 0, mid, lo), np.where(f < 0, hi, mid)
    return 0.5 * (lo + hi) / d


def paddleModes(kind, hinge, d, k, kappa, points=4001):
    """Displacement coefficients: X(z) = c0 cosh k(z + d) + sum c_n cos kappa_n (z + d), X the
    paddle's profile (1 at the still-water level), by orthogonality over -d < z < 0."""
    z = np.linspace(-d, 0, points)
    X = np.ones_like(z) if kind == "piston" else np.clip((z + d - hinge) / (d - hinge), 0, None)
    f0 = np.cosh(k * (z + d))
    c0 = np.trapz(X * f0, z) / np.trapz(f0 * f0, z)
    F = np.cos(np.outer(kappa, z + d))
    cn = np.trapz(X * F, z, axis=1) / np.trapz(F * F, z, axis=1)
    return c0, cn, z, X


def linearField(kind, hinge, d, H, omega, g, xs, modes):
    """Complex amplitudes c(x) of eta = Re{c exp(i omega t)} for the paddle X(z) sin(omega t)
    whose progressive wave has the height H; and the progressive part alone."""
    k = float(waveNumber(omega, d, g))
    kappa = evanescentWaveNumbers(omega, d, g, modes)
    c0, cn, _, _ = paddleModes(kind, hinge, d, k, kappa)
    # potential phi = sum a_n f_n(z) exp(...) exp(i omega t), u = d phi/dx = paddle velocity at x = 0,
    # eta = -(1/g) d phi/dt at z = 0. Progressive: eta_0 = (omega^2 / (g k)) c0 cosh kd in phase with
    # the velocity; mode n: -(omega^2 / (g kappa_n)) c_n cos kappa_n d, in phase with the displacement.
    P = omega * omega / (g * k) * c0 * np.cosh(k * d)
    E = -omega * omega / (g * kappa) * cn * np.cos(kappa * d)
    xs = np.asarray(xs, dtype=float)
    scale = H / 2 / abs(P)
    displacement = -1j          # sin(omega t) = Re{-i exp(i omega t)}
    progressive = displacement * 1j * P * np.exp(-1j * k * xs) * scale
    evanescent = displacement * (np.exp(-np.outer(xs, kappa)) @ E) * scale
    return progressive + evanescent, progressive, k, kappa, scale * displacement * E


def splitField(xs, c, k, kappa):
    """Least squares of c(x) as A exp(-i k x) + B1 exp(-kappa_1 x) + B2 exp(-kappa_2 x)."""
    M = np.c_[np.exp(-1j * k * xs), np.exp(-kappa[0] * xs), np.exp(-kappa[1] * xs)]
    sol, *_ = np.linalg.lstsq(M, c, rcond=None)
    return sol


def main(argv):
    p = caseArguments(__doc__)
    p.add_argument("case")
    p.add_argument("-function", default="gauges")
    p.add_argument("-window", type=float, nargs=2, metavar=("T0", "T1"))
    p.add_argument("-modes", type=int, default=200)
    a = p.parse_args(argv)
    kind, d, H, omega, hinge = regularWave(a.case)
    if kind not in ("flap", "piston"):
        sys.exit(f"nearField: {a.case}/constant/waveProperties: a flap or piston wavemaker is needed, not {kind}")
    g = gravity(a.case)
    T = 2 * np.pi / omega
    xs, table, _ = gaugeTables(a.case, a.function)
    t = table[:, 0]
    t0, t1 = a.window or (4 * T, min(t[-1], 12 * T))
    order = sorted(set(xs))
    lin, prog, k, kappa, _ = linearField(kind, hinge, d, H, omega, g, order, a.modes)
    L = 2 * np.pi / k
    sph = []
    for x in order:
        amp, phase = firstHarmonic(t, table[:, 1 + xs.index(x)], omega, t0, t1)
        sph.append(amp * np.exp(-1j * phase))     # a cos(omega t - p) = Re{a exp(-i p) exp(i omega t)}
    sph = np.array(sph)
    print(f"# nearField: {os.path.abspath(a.case)}: {kind}, d = {d:g} m, H = {H:g} m, T = {T:.5g} s, "
          f"lambda = {L:.5g} m, {a.modes} evanescent modes; SPH window {t0:.4g} .. {t1:.4g} s")
    print("| x [m] | x/lambda | linear |eta| / (H/2) | SPH / linear | SPH lead on linear [deg] |")
    print("|---|---|---|---|---|")
    for x, c, s in zip(order, lin, sph):
        r = s / c
        print(f"| {x:g} | {x / L:.3f} | {abs(c) / (H / 2):.3f} | {abs(r):.3f} | {np.degrees(np.angle(r)):+.1f} |")
    xs_ = np.array(order)
    use = (xs_ >= L / 8 - 1e-12) & (xs_ <= 1.5 * L + 1e-12)
    if use.sum() >= 4:
        ref = prog[0] * np.exp(1j * k * xs_[0])     # linear theory's progressive wave at x = 0 (the paddle's velocity)
        for name, c in (("linear theory", lin), ("SPH", sph)):
            A, B1, B2 = splitField(xs_[use], c[use], k, kappa)
            r = A / ref
            print(f"{name}: progressive wave {abs(r):.3f} of the target at {np.degrees(np.angle(r)):+.1f} deg from the "
                  f"paddle's velocity (+: early); modes 1, 2 at x = 0: {abs(B1) / (H / 2):.3f}, {abs(B2) / (H / 2):.3f} of H/2 "
                  f"({use.sum()} gauges, lambda/8 .. 1.5 lambda)")
    else:
        print("(fewer than 4 gauges between lambda/8 and 1.5 lambda: no split into progressive wave and modes)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
