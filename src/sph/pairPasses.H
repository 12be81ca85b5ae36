#pragma once
// The pair passes of a step, each the list of its terms run by the one neighbour
// iteration of pairLoop.H, instantiated for the combination of policies that
// system/sphSchemes chose (sphSchemes.H). A policy that is off is a null term.
//
// The kernel gradient factor of the pairs is either stored by the kernel-sum pass and
// read by the force pass, or computed again there (gradientFactors.H).

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "continuity.H"
#include "densityDiffusion.H"
#include "densityFilter.H"
#include "gradientCorrection.H"
#include "gradientFactors.H"
#include "momentum.H"
#include "neighbourList.H"
#include "numberDensity.H"
#include "pairLoop.H"
#include "particleSet.H"
#include "resizeForOverwrite.H"
#include "sphFields.H"

namespace swf::pairPasses {

// Kernel sums (physics.md eqs. 14-16): V_i, N_i and, with the Shepard filter, rho^_i.
// With cached gradient factors it also stores F_ij of every pair in f.pairGradFactor.
// Returns the largest N over fluid particles.
template<class Kernel, class Filter, class GradientFactors = ComputedGradientFactors>
std::uint32_t kernelSums(const Kernel& kernel, const NeighbourList& nl, const ParticleSet& P, SphFields& f)
{
    if constexpr (GradientFactors::cached) resizeForOverwrite(f.pairGradFactor, nl.pairs());
    double* pairF = f.pairGradFactor.data();
    const double* x = P.x.data();
    const double* z = P.z.data();
    const NumberDensityTerm numberDensity{kernel.W(0.0), kernel.support() * kernel.support(), f.V.data(),
                                          f.N.data()};
    const ShepardFilterTerm shepard{kernel.W(0.0), P.rho.data(), f.rhoFiltered.data()};
    forEachNeighbourhood(nl, P.size(), [&](ParticleNeighbours& nb) {
        // F to the pair cache, or to the neighbourhood's own buffer when there is none.
        double* store = GradientFactors::cached ? pairF + nl.offset(nb.i) : nb.Fbuffer;
        if constexpr (Filter::enabled)
            sumPairsEvaluating(nb, kernel, x, z, store, IdentityCorrection{}, numberDensity, shepard);
        else sumPairsEvaluating(nb, kernel, x, z, store, IdentityCorrection{}, numberDensity);
    });
    std::uint32_t nMax = 0;
#pragma omp parallel for schedule(static) reduction(max : nMax)
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == std::uint8_t(ParticleType::fluid)) nMax = std::max(nMax, f.N[i]);
    return nMax;
}

// A term that only keeps the L_i its pass hands it.
struct StoreCorrection
{
    static constexpr int sums = 0;
    CorrectionMatrix* L;
    struct Local
    {
        void start(double*) const {}
        void pair(double*, const Pair&) const {}
    };
    Local at(std::size_t) const { return {}; }
    void finish(std::size_t i, const double*, const CorrectionMatrix& Li) const { L[i] = Li; }
};

// L_i of every particle (the force pass builds each from the moments it sums along
// with the forces; this is for inspecting them). The identity for boundary particles.
template<class Kernel>
std::vector<CorrectionMatrix> correctionMatrices(const Kernel& kernel, const BonetLokCorrection& correction,
                                                 const NeighbourList& nl, const ParticleSet& P, const SphFields& f)
{
    std::vector<CorrectionMatrix> L(P.size());
    const CorrectionMoments moments{correction, f.V.data(), f.N.data()};
    const StoreCorrection store{L.data()};
    forEachNeighbourhood(
        nl, P.size(),
        [&](ParticleNeighbours& nb) {
            nb.evaluate<KernelValues::gradient>(kernel, P.x.data(), P.z.data());
            sumPairs<false>(nb, P.x.data(), P.z.data(), moments, store);
        },
        [&](std::size_t i) { return P.type[i] == std::uint8_t(ParticleType::fluid); });
    return L;
}

// Continuity and momentum (physics.md eqs. 10-13) with the density diffusion:
// fluid particles get continuity, momentum and diffusion, with L_i when the correction
// is on; boundary particles of the dynamic wall treatment get the continuity equation
// only (and the identity), the others nothing. continuityGhostVelocity: the fluid's
// continuity reads the neighbours' uDiv, wDiv (a wall's mirrored velocity, mdbcWall.H).
template<class GradientFactors = ComputedGradientFactors, class Kernel, class Correction, class Viscosity,
         class Diffusion>
void forces(const Kernel& kernel, const Correction& correction, const Viscosity& viscosity,
            const Diffusion& diffusion, const NeighbourList& nl, const ParticleSet& P, SphFields& f,
            double gx, double gz, bool boundaryContinuity, bool continuityGhostVelocity = false)
{
    if (continuityGhostVelocity && (f.uDiv.size() != P.size() || f.wDiv.size() != P.size()))
        throw std::logic_error("forces: the continuity term reads ghost velocities, SphFields has none");
    const std::size_t n = P.size();
    const double* x = P.x.data();
    const double* z = P.z.data();
    if constexpr (Viscosity::needsSoundSpeed)
        if (f.c.size() != n) throw std::logic_error("forces: the viscosity needs sound speeds, SphFields has none");
    // p / rho^2 for the symmetric pressure term; p / rho and m / rho for the split one (momentum.H).
    constexpr bool splitPressure = Correction::splitPressure;
    double* pOverRho2 = f.pOverRho2.data();
    if constexpr (splitPressure)
    {
        f.pOverRho.resize(n);
        f.mOverRho.resize(n);
    }
    double* pOverRho = f.pOverRho.data();
    double* mOverRho = f.mOverRho.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if constexpr (splitPressure)
        {
            pOverRho[i] = P.p[i] / P.rho[i];
            mOverRho[i] = P.mass[i] / P.rho[i];
        }
        else pOverRho2[i] = P.p[i] / (P.rho[i] * P.rho[i]);
    }
    if constexpr (Diffusion::needsDensityGradient)
    {
        // <grad rho>^L of every particle, renormalised wherever M is well conditioned.
        f.gradRhoX.resize(n);
        f.gradRhoZ.resize(n);
        BonetLokCorrection renormalisation;
        renormalisation.minNeighbours = 0;
        const CorrectionMoments moments{renormalisation, f.V.data(), f.N.data()};
        const DensityGradientTerm gradient{P.rho.data(), f.V.data(), f.gradRhoX.data(), f.gradRhoZ.data()};
        forEachNeighbourhood(nl, n, [&](ParticleNeighbours& nb) {
            if constexpr (GradientFactors::cached) nb.useCached(f.pairGradFactor.data() + nl.offset(nb.i));
            else nb.evaluate<KernelValues::gradient>(kernel, x, z);
            sumPairs<false>(nb, x, z, moments, gradient);
        });
    }

    constexpr bool corrected = Correction::enabled;
    using Moments = std::conditional_t<corrected, CorrectionMoments, IdentityCorrection>;
    Moments moments{};
    if constexpr (corrected) moments = CorrectionMoments{correction, f.V.data(), f.N.data()};
    constexpr bool highPass = [] {
        if constexpr (requires { Correction::highPass; }) return Correction::highPass;
        else return false;
    }();
    if (highPass && !f.continuityCorrectionMean)
        throw std::logic_error("forces: the high-pass continuity correction has no state");
    if (highPass) f.continuityIncrement.resize(n);
    const ContinuityTerm<corrected, highPass> continuity{continuityGhostVelocity ? f.uDiv.data() : P.u.data(),
                                               continuityGhostVelocity ? f.wDiv.data() : P.w.data(), P.mass.data(),
                                               f.drhodt.data(), f.continuityCorrectionMean, f.continuityIncrement.data()};
    const ContinuityTerm<false> boundaryContinuity_{P.u.data(), P.w.data(), P.mass.data(), f.drhodt.data()};
    // The velocity the viscous term sees: the walls' ghost velocity where there is one.
    const MomentumTerm<Viscosity, splitPressure> momentum{viscosity,
                                           splitPressure ? pOverRho : pOverRho2,
                                           mOverRho,
                                           P.rho.data(),
                                           P.mass.data(),
                                           f.uVisc.empty() ? P.u.data() : f.uVisc.data(),
                                           f.wVisc.empty() ? P.w.data() : f.wVisc.data(),
                                           f.c.data(),
                                           f.ax.data(),
                                           f.az.data(),
                                           gx,
                                           gz,
                                           P.type.data()};
    // apply continuity: L_i for the continuity term, the identity for the momentum term.
    const auto momentumTerm = [&] {
        if constexpr (Correction::correctsMomentum) return momentum;
        else return Uncorrected<std::remove_cv_t<decltype(momentum)>>{momentum};
    }();
    const DensityDiffusionTerm<Diffusion> diffusive{diffusion,       P.rho.data(),    f.V.data(),
                                                    z,               P.type.data(),   f.gradRhoX.data(),
                                                    f.gradRhoZ.data(), f.drhodt.data()};

    if (!boundaryContinuity)
    {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            if (P.type[i] != std::uint8_t(ParticleType::fluid)) f.drhodt[i] = f.ax[i] = f.az[i] = 0.0;
    }
    forEachNeighbourhood(nl, n, [&](ParticleNeighbours& nb) {
        const std::size_t i = nb.i;
        const bool fluid = P.type[i] == std::uint8_t(ParticleType::fluid);
        if constexpr (GradientFactors::cached) nb.useCached(f.pairGradFactor.data() + nl.offset(i));
        else nb.evaluate<KernelValues::gradient>(kernel, x, z);
        if (fluid) sumPairs<false>(nb, x, z, moments, continuity, diffusive, momentumTerm);
        else
        {
            sumPairs<false>(nb, x, z, IdentityCorrection{}, boundaryContinuity_);
            f.ax[i] = f.az[i] = 0.0;
        }
    }, [&](std::size_t i) { return boundaryContinuity || P.type[i] == std::uint8_t(ParticleType::fluid); });
}

} // namespace swf::pairPasses
