#pragma once
// Per-particle quantities that the method derives within a step (not state: they are
// recomputed from the particles every step, so they need no reordering or restart).

#include <cstdint>
#include <vector>

namespace swf {

struct SphFields
{
    std::vector<double> V;               // volume 1 / sum_j W_ij (physics.md eq. 14)
    std::vector<std::uint32_t> N;        // particles within the support, self included
    std::vector<std::uint8_t> freeSurface;
    std::vector<double> rhoFiltered;     // Shepard-filtered density (eq. 15)
    std::vector<double> ax, az;          // dv/dt (eq. 11)
    std::vector<double> drhodt;          // drho/dt (eq. 10)
    std::vector<double> c;               // local sound speed, when the viscosity needs it
    std::vector<double> uVisc, wVisc;    // velocity a neighbour shows the viscous term: the
                                         // ghost velocity of an Adami or mdbc wall (empty
                                         // without: the pair loops then read u, w)
    std::vector<double> uDiv, wDiv;      // velocity a neighbour shows the continuity term: the
                                         // fluid's mirrored through an mdbc wall (boundaryVelocity
                                         // mirrored); empty otherwise (the term then reads u, w)
    std::vector<double> uOld, wOld, rhoOld;   // state at t^n, kept through the step (eq. 18)
    std::vector<double> scratchX, scratchZ;   // corrections computed before they are applied
    std::vector<double> pOverRho2;            // p / rho^2, once per particle for the pair loop
    std::vector<double> gradRhoX, gradRhoZ;   // renormalised density gradient (delta-SPH only)
    std::vector<double> passSums;             // per-particle sums a pass keeps for its second loop
    std::vector<double> pOverRho, mOverRho;   // p / rho, m / rho, for the split pressure term (momentum.H)
    std::vector<double> continuityIncrement;  // the continuity correction's increment c_i (high-pass form)
    const double* continuityCorrectionMean = nullptr;   // its running mean, the particles' state (ParticleSet)
    std::vector<double> pairGradFactor;       // (dW/dr)/r of every pair, in the neighbour list's
                                              // order, when the gradient factors are cached

    // The arrays of every scheme, and those that only some use: ghost velocities (Adami
    // walls), sound speeds (artificial viscosity) and the continuity's velocities (mdbc
    // mirrored), 40 B per particle left out otherwise.
    void resize(std::size_t n, bool ghostVelocities = false, bool soundSpeeds = false,
                bool continuityVelocities = false)
    {
        for (auto* a : {&V, &rhoFiltered, &ax, &az, &drhodt, &uOld, &wOld, &rhoOld, &scratchX, &scratchZ, &pOverRho2})
            a->resize(n);
        for (auto* a : {&uVisc, &wVisc}) a->resize(ghostVelocities ? n : 0);
        for (auto* a : {&uDiv, &wDiv}) a->resize(continuityVelocities ? n : 0);
        c.resize(soundSpeeds ? n : 0);
        N.resize(n);
        freeSurface.resize(n);
    }
};

} // namespace swf
