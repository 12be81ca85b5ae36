#pragma once
// Particle shifting (Xu, Stansby & Laurence 2009; Shadloo et al. 2012), physics.md eq. 17:
//   dr_i = beta r0_i^2 v_max dt sum_j r_ij / r_ij^3,   r0_i = mean distance to the neighbours
// applied to fluid particles after the position update (free-surface particles are
// spared unless shiftFreeSurface); no property is interpolated afterwards.
// Boundary particles are never shifted but count as neighbours.
//
// deltaPlus (Sun, Colagrossi, Marrone & Zhang 2017, the delta+-SPH shifting):
//   dr_i = - C CFL Ma (2h)^2 sum_j [1 + R (W_ij / W(dx))^n] grad_i W_ij V_j,   Ma = v_max / c0,
//   R = 0.2, n = 4, C = `coefficient` (1 in the paper), 2h = the kernel support,
// a Fickian shift with a tensile-instability term. Near the free surface (N_i below
// surfaceFraction * max N, 0.9 by default: the first three rows or so) only the part
// tangent to the surface is kept, dr' = (I - n (x) n) dr with n = - grad C / |grad C|,
// C = sum_j V_j W_ij, so that no particle is pushed out of the water or into it.
//   shifting { type deltaPlus; coefficient 1; surfaceFraction 0.9; taylorCorrection yes; }
// taylorCorrection (default yes): a shifted particle takes the velocity and density of the
// flow at its new position, to first order (Xu, Stansby & Laurence 2009, sec. 3.3; the
// delta+-SPH of Sun et al. 2017 puts the same dr . grad terms in its equations),
//   phi_i <- phi_i + dr_i . grad phi_i,   phi = u, w, rho,
//   grad phi_i = M_i^-1 sum_j (phi_j - phi_i) grad_i W_ij V_j,   M_i = sum_j (r_j - r_i) (x) grad_i W_ij V_j,
// (M_i symmetric for a radial kernel: the moments of eq. 14, applied as L_i is there) the gradient exact for a linear field on any support where M_i is invertible (det M_i
// above 0.25; 1 on a full lattice; below it, in a thin support, the fields are left as
// they are). Without it (`taylorCorrection no;`, the form before 2026-12-25) a particle
// carries its velocity to a place where the flow's is another: in the flap tank at
// lambda/40 that took 14 % of the wave's height by x = lambda (docs/validation.md).

#include <cmath>
#include <vector>

#include "neighbourList.H"
#include "pairLoop.H"
#include "particleSet.H"
#include "sphFields.H"

namespace swf {

// sum_j r_ij / r_ij^3 and r0_i over the support. Pairs outside the support (or
// coincident) are masked, not skipped, so that the loop vectorises.
struct ShiftingTerm
{
    static constexpr int sums = 4;     // sum r_ij, count, sum r_ij/r^3 (x, z)
    double support2 = 0, scale = 0;    // scale = beta v_max dt
    double* dx = nullptr;
    double* dz = nullptr;

    struct Local
    {
        double support2;
        void start(double* s) const { s[0] = s[1] = s[2] = s[3] = 0; }
        void pair(double* s, const Pair& p) const
        {
            const bool inside = p.r2 < support2 && p.r2 > 0;
            const double r = std::sqrt(p.r2);
            const double inv3 = 1.0 / (inside ? p.r2 * r : 1.0) * (inside ? 1.0 : 0.0);   // no 1/0 in a masked lane
            s[0] += inside ? r : 0.0;
            s[1] += inside ? 1.0 : 0.0;
            s[2] += p.ex * inv3;
            s[3] += p.ez * inv3;
        }
    };
    Local at(std::size_t) const { return {support2}; }
    void finish(std::size_t i, const double* s, const CorrectionMatrix&) const
    {
        const double r0 = s[1] > 0 ? s[0] / s[1] : 0.0;
        dx[i] = s[2] * (scale * r0 * r0);
        dz[i] = s[3] * (scale * r0 * r0);
    }
};

inline void shiftParticles(const NeighbourList& nl, ParticleSet& P, SphFields& f, double support, double beta,
                           double vMax, double dt, bool shiftFreeSurface, double minNeighbours)
{
    const std::size_t n = P.size();
    const ShiftingTerm shifting{support * support, beta * vMax * dt, f.scratchX.data(), f.scratchZ.data()};
    const auto shifted = [&](std::size_t i) {
        return P.type[i] == std::uint8_t(ParticleType::fluid) &&
               (shiftFreeSurface || (!f.freeSurface[i] && double(f.N[i]) >= minNeighbours));
    };
    forEachNeighbourhood(
        nl, n, [&](ParticleNeighbours& nb) { sumPairs<true>(nb, P.x.data(), P.z.data(), IdentityCorrection{}, shifting); },
        shifted);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (shifted(i))
        {
            P.x[i] += f.scratchX[i];
            P.z[i] += f.scratchZ[i];
        }
}

// sum_j [1 + R (W/W(dx))^4] F r_ij V_j (the shift direction), sum_j F r_ij V_j (the
// colour gradient), and for the Taylor correction (Taylor: the sums are chosen before the
// loop, four without it) the moments M_i and the differences sum_j (phi_j - phi_i)
// grad_i W_ij V_j of u, w and rho; vectorised.
template<bool Taylor>
struct DeltaPlusShiftingTerm
{
    static constexpr int sums = Taylor ? 13 : 4;
    const double* V = nullptr;
    const double* u = nullptr;
    const double* w = nullptr;
    const double* rho = nullptr;
    double invWdx = 0, R = 0.2;
    double* out = nullptr;      // `sums` per particle

    struct Local
    {
        const double* __restrict V;
        const double* __restrict u;
        const double* __restrict w;
        const double* __restrict rho;
        double ui, wi, rhoi, invWdx, R;
        void start(double* s) const
        {
            for (int k = 0; k < sums; ++k) s[k] = 0;
        }
        void pair(double* s, const Pair& p) const
        {
            const double q = p.W * invWdx, q2 = q * q;
            const double g = p.F * V[p.j];
            const double gx = g * p.ex, gz = g * p.ez;      // grad_i W_ij V_j
            const double a = (1.0 + R * q2 * q2) * g;
            s[0] += a * p.ex;
            s[1] += a * p.ez;
            s[2] += gx;
            s[3] += gz;
            if constexpr (Taylor)
            {
                // M = sum (r_j - r_i) (x) grad_i W V = -sum V F r_ij (x) r_ij: xx, xz, zz
                s[4] -= p.ex * gx;
                s[5] -= p.ex * gz;
                s[6] -= p.ez * gz;
                const double du = u[p.j] - ui, dw = w[p.j] - wi, dr = rho[p.j] - rhoi;
                s[7] += du * gx;
                s[8] += du * gz;
                s[9] += dw * gx;
                s[10] += dw * gz;
                s[11] += dr * gx;
                s[12] += dr * gz;
            }
        }
    };
    Local at(std::size_t i) const { return {V, u, w, rho, u[i], w[i], rho[i], invWdx, R}; }
    void finish(std::size_t i, const double* s, const CorrectionMatrix&) const
    {
        for (int k = 0; k < sums; ++k) out[sums * i + k] = s[k];
    }
};

// The first-order gradient grad phi = M^-1 b of the sums above (M at s[4..6] as xx, xz, zz;
// b = sum_j (phi_j - phi_i) grad_i W_ij V_j at s[7..12], two components per field), applied
// as the kernel gradient correction applies L_i; false where det M <= limit.
inline bool taylorGradients(const double* s, double limit, double (&gradient)[3][2])
{
    const double Mxx = s[4], Mxz = s[5], Mzz = s[6];
    const double det = Mxx * Mzz - Mxz * Mxz;
    if (!(det > limit)) return false;
    for (int f = 0; f < 3; ++f)
    {
        gradient[f][0] = s[7 + 2 * f];
        gradient[f][1] = s[8 + 2 * f];
        applyCorrection(Mzz / det, -Mxz / det, Mxx / det, gradient[f][0], gradient[f][1]);
    }
    return true;
}

template<bool Taylor, class Kernel>
void shiftParticlesDeltaPlusWith(const Kernel& kernel, const NeighbourList& nl, ParticleSet& P, SphFields& f,
                                 double dx, double scale, double surfaceNeighbours)
{
    constexpr int m = DeltaPlusShiftingTerm<Taylor>::sums;
    constexpr double determinantLimit = 0.25;
    const std::size_t n = P.size();
    std::vector<double>& sums = f.passSums;     // kept between steps: no allocation per step
    sums.resize(m * n);
    const DeltaPlusShiftingTerm<Taylor> shifting{f.V.data(), P.u.data(), P.w.data(), P.rho.data(),
                                         1.0 / kernel.W(dx), 0.2, sums.data()};
    forEachNeighbourhood(
        nl, n,
        [&](ParticleNeighbours& nb) {
            nb.evaluate<KernelValues::valueAndGradient>(kernel, P.x.data(), P.z.data());
            sumPairs<true>(nb, P.x.data(), P.z.data(), IdentityCorrection{}, shifting);
        },
        [&](std::size_t i) { return P.type[i] == std::uint8_t(ParticleType::fluid); });
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (P.type[i] != std::uint8_t(ParticleType::fluid)) continue;
        const double* s = sums.data() + m * i;
        double sx = -scale * s[0], sz = -scale * s[1];
        if (double(f.N[i]) < surfaceNeighbours)
        {
            const double gn = std::hypot(s[2], s[3]);
            if (gn > 0)
            {
                const double nx = -s[2] / gn, nz = -s[3] / gn;
                const double dn = sx * nx + sz * nz;
                sx -= dn * nx;
                sz -= dn * nz;
            }
        }
        P.x[i] += sx;
        P.z[i] += sz;
        if constexpr (Taylor)
        {
            double g[3][2];
            if (taylorGradients(s, determinantLimit, g))
            {
                P.u[i] += sx * g[0][0] + sz * g[0][1];
                P.w[i] += sx * g[1][0] + sz * g[1][1];
                P.rho[i] += sx * g[2][0] + sz * g[2][1];
            }
        }
    }
}

// scale = C CFL Ma (2h)^2; surfaceNeighbours = surfaceFraction * max N.
template<class Kernel>
void shiftParticlesDeltaPlus(const Kernel& kernel, const NeighbourList& nl, ParticleSet& P, SphFields& f, double dx,
                             double scale, double surfaceNeighbours, bool taylorCorrection)
{
    if (taylorCorrection)
        shiftParticlesDeltaPlusWith<true>(kernel, nl, P, f, dx, scale, surfaceNeighbours);
    else
        shiftParticlesDeltaPlusWith<false>(kernel, nl, P, f, dx, scale, surfaceNeighbours);
}

} // namespace swf
