#pragma once
// Free surface: detection by neighbour count and Ozbulut's velocity correction
// (physics.md eq. 16).
//   free surface:  N_i < threshold * max_k N_k      (fluid particles, every evaluation)
//   dv_i = sum_j (v_j - v_i) W_ij / sum_j W_ij,   v_i <- v_i + epsilon dv_i   (flagged only)
// The correction of every flagged particle is computed from the same velocities and
// applied afterwards, so the result does not depend on the order of the particles.

#include <cmath>

#include "neighbourList.H"
#include "pairLoop.H"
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

// dv_i of eq. 16 (sum_j W_ij, self included, is 1/V_i), kept in f.scratchX, scratchZ.
struct FreeSurfaceVelocityTerm
{
    static constexpr int sums = 2;
    const double* u = nullptr;
    const double* w = nullptr;
    const double* V = nullptr;
    double* dvX = nullptr;
    double* dvZ = nullptr;

    struct Local
    {
        const double* __restrict u;
        const double* __restrict w;
        double ui, wi;
        void start(double* s) const { s[0] = s[1] = 0; }
        void pair(double* s, const Pair& p) const
        {
            s[0] += (u[p.j] - ui) * p.W;
            s[1] += (w[p.j] - wi) * p.W;
        }
    };
    Local at(std::size_t i) const { return {u, w, u[i], w[i]}; }
    void finish(std::size_t i, const double* s, const CorrectionMatrix&) const
    {
        dvX[i] = s[0] * V[i];
        dvZ[i] = s[1] * V[i];
    }
};

template<class Kernel>
void correctFreeSurfaceVelocity(const Kernel& kernel, const NeighbourList& nl, ParticleSet& P, SphFields& f,
                                double epsilon)
{
    const std::size_t n = P.size();
    const FreeSurfaceVelocityTerm dv{P.u.data(), P.w.data(), f.V.data(), f.scratchX.data(), f.scratchZ.data()};
    forEachNeighbourhood(
        nl, n,
        [&](ParticleNeighbours& nb) {
            nb.evaluate<KernelValues::value>(kernel, P.x.data(), P.z.data());
            sumPairs<true>(nb, P.x.data(), P.z.data(), IdentityCorrection{}, dv);
        },
        [&](std::size_t i) { return f.freeSurface[i] != 0; });
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (f.freeSurface[i])
        {
            P.u[i] += epsilon * f.scratchX[i];
            P.w[i] += epsilon * f.scratchZ[i];
        }
}

} // namespace swf
