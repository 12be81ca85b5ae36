#pragma once
// Particle shifting (Xu, Stansby & Laurence 2009; Shadloo et al. 2012), physics.md eq. 17:
//   dr_i = beta r0_i^2 v_max dt sum_j r_ij / r_ij^3,   r0_i = mean distance to the neighbours
// applied to fluid particles after the position update (free-surface particles are
// spared unless shiftFreeSurface); no property is interpolated afterwards.
// Boundary particles are never shifted but count as neighbours.

#include <cmath>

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
    forEachNeighbourhood(nl, n, [&](ParticleNeighbours& nb) {
        const std::size_t i = nb.i;
        const bool shift = P.type[i] == std::uint8_t(ParticleType::fluid) &&
                           (shiftFreeSurface || (!f.freeSurface[i] && double(f.N[i]) >= minNeighbours));
        if (!shift)
        {
            f.scratchX[i] = f.scratchZ[i] = 0;
            return;
        }
        sumPairs<true>(nb, P.x.data(), P.z.data(), IdentityCorrection{}, shifting);
    });
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        P.x[i] += f.scratchX[i];
        P.z[i] += f.scratchZ[i];
    }
}

} // namespace swf
