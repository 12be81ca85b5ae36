#pragma once
// Free surface: detection by neighbour count and Ozbulut's velocity correction
// (physics.md eq. 16).
//   free surface:  N_i < threshold * max_k N_k      (fluid particles, every evaluation)
//   dv_i = sum_j (v_j - v_i) W_ij / sum_j W_ij,   v_i <- v_i + epsilon dv_i   (flagged only)
// The correction of every flagged particle is computed from the same velocities and
// applied afterwards, so the result does not depend on the order of the particles.

#include <cmath>

#include "neighbourList.H"
#include "particleSet.H"
#include "sphFields.H"

namespace swf {

// Sets f.freeSurface; returns the number of flagged particles.
inline std::size_t detectFreeSurface(const ParticleSet& P, SphFields& f, std::uint32_t nMax, double threshold)
{
    const double limit = threshold * double(nMax);
    std::size_t flagged = 0;
#pragma omp parallel for schedule(static) reduction(+ : flagged)
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const bool fs = P.type[i] == std::uint8_t(ParticleType::fluid) && double(f.N[i]) < limit;
        f.freeSurface[i] = fs;
        flagged += fs;
    }
    return flagged;
}

template<class Kernel>
void correctFreeSurfaceVelocity(const Kernel& kernel, const NeighbourList& nl, ParticleSet& P, SphFields& f,
                                double epsilon)
{
    const std::size_t n = P.size();
    const double* x = P.x.data();
    const double* z = P.z.data();
    const double* u = P.u.data();
    const double* w = P.w.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        double du = 0, dw = 0;
        if (f.freeSurface[i])
        {
            std::uint32_t js[NeighbourList::maxNeighbours];
            const int count = nl.gather(i, js);
            const double xi = x[i], zi = z[i], ui = u[i], wi = w[i];
#pragma omp simd reduction(+ : du, dw)
            for (int k = 0; k < count; ++k)
            {
                const std::uint32_t j = js[k];
                const double ex = xi - x[j], ez = zi - z[j];
                const double W = kernel.W(std::sqrt(ex * ex + ez * ez));
                du += (u[j] - ui) * W;
                dw += (w[j] - wi) * W;
            }
            // sum_j W_ij, self included, is 1/V_i.
            du *= f.V[i];
            dw *= f.V[i];
        }
        f.scratchX[i] = du;
        f.scratchZ[i] = dw;
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (f.freeSurface[i])
        {
            P.u[i] += epsilon * f.scratchX[i];
            P.w[i] += epsilon * f.scratchZ[i];
        }
}

} // namespace swf
