#pragma once
// Particle shifting (Xu, Stansby & Laurence 2009; Shadloo et al. 2012), physics.md eq. 17:
//   dr_i = beta r0_i^2 v_max dt sum_j r_ij / r_ij^3,   r0_i = mean distance to the neighbours
// applied to fluid particles after the position update (free-surface particles are
// spared unless shiftFreeSurface); no property is interpolated afterwards.
// Boundary particles are never shifted but count as neighbours.

#include <cmath>

#include "neighbourList.H"
#include "particleSet.H"
#include "sphFields.H"

namespace swf {

inline void shiftParticles(const NeighbourList& nl, ParticleSet& P, SphFields& f, double support, double beta,
                           double vMax, double dt, bool shiftFreeSurface, double minNeighbours)
{
    const std::size_t n = P.size();
    const double* x = P.x.data();
    const double* z = P.z.data();
    const double support2 = support * support;
    const double scale = beta * vMax * dt;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        double sx = 0, sz = 0;
        const bool shift = P.type[i] == std::uint8_t(ParticleType::fluid) &&
                           (shiftFreeSurface || (!f.freeSurface[i] && double(f.N[i]) >= minNeighbours));
        if (shift)
        {
            double sumR = 0;
            int count = 0;
            std::uint32_t js[NeighbourList::maxNeighbours];
            const int neighbours = nl.gather(i, js);
            const double xi = x[i], zi = z[i];
            // Pairs outside the support (or coincident) are masked, not skipped, so that
            // the loop vectorises.
#pragma omp simd reduction(+ : sumR, count, sx, sz)
            for (int k = 0; k < neighbours; ++k)
            {
                const std::uint32_t j = js[k];
                const double ex = xi - x[j], ez = zi - z[j];
                const double r2 = ex * ex + ez * ez;
                const bool inside = r2 < support2 && r2 > 0;
                const double r = std::sqrt(r2);
                const double inv3 = 1.0 / (inside ? r2 * r : 1.0) * (inside ? 1.0 : 0.0);   // no 1/0 in a masked lane
                sumR += inside ? r : 0.0;
                count += inside;
                sx += ex * inv3;
                sz += ez * inv3;
            }
            const double r0 = count ? sumR / count : 0.0;
            sx *= scale * r0 * r0;
            sz *= scale * r0 * r0;
        }
        f.scratchX[i] = sx;
        f.scratchZ[i] = sz;
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        P.x[i] += f.scratchX[i];
        P.z[i] += f.scratchZ[i];
    }
}

} // namespace swf
