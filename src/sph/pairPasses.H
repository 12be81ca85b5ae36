#pragma once
// The pair passes of a step: each is "for every particle i, for every neighbour j,
// apply this equation", written once over contiguous arrays and instantiated for the
// combination of policies that system/sphSchemes chose (see sphSchemes.H). A policy
// that is off is a type whose branch `if constexpr` removes: nothing of it is left
// in the loop.
//
// Each pass decodes the neighbours of i into a buffer on its stack (neighbourList.H).
// The kernel gradient factor of the pairs is either stored by the kernel-sum pass and
// read by the force pass, or computed again there (gradientFactors.H).

#include <cmath>
#include <stdexcept>
#include <vector>

#include "densityDiffusion.H"
#include "equationOfState.H"
#include "gradientFactors.H"
#include "neighbourList.H"
#include "particleSet.H"
#include "resizeForOverwrite.H"
#include "sphFields.H"
#include "sphSchemes.H"

namespace swf::pairPasses {

// Kernel sums (physics.md eqs. 14-16): V_i = 1/sum_j W_ij, N_i, and, with the Shepard
// filter, rho^_i = sum_j rho_j W_ij / sum_j W_ij (self term included in all sums).
// With cached gradient factors it also stores F_ij of every pair in f.pairGradFactor.
// Returns the largest N over fluid particles.
template<class Kernel, class Filter, class GradientFactors = ComputedGradientFactors>
std::uint32_t kernelSums(const Kernel& kernel, const NeighbourList& nl, const ParticleSet& P, SphFields& f)
{
    const std::size_t n = P.size();
    const double W0 = kernel.W(0.0), support2 = kernel.support() * kernel.support();
    const double* x = P.x.data();
    const double* z = P.z.data();
    const double* rho = P.rho.data();
    const double rTiny = 1e-12 * kernel.h;
    if constexpr (GradientFactors::cached) resizeForOverwrite(f.pairGradFactor, nl.pairs());
    double* __restrict pairF = f.pairGradFactor.data();
    std::uint32_t nMax = 0;
#pragma omp parallel for schedule(static) reduction(max : nMax)
    for (std::size_t i = 0; i < n; ++i)
    {
        std::uint32_t js[NeighbourList::maxNeighbours];
        const int count_i = nl.gather(i, js);
        double* __restrict Fi = GradientFactors::cached ? pairF + nl.offset(i) : nullptr;
        double sumW = W0, sumRhoW = W0 * rho[i];
        std::uint32_t count = 1;
        const double xi = x[i], zi = z[i];
        // An indexed loop over the buffer, so that the compiler vectorises it (sqrt and
        // the kernel are most of this pass's arithmetic).
#pragma omp simd reduction(+ : sumW, sumRhoW, count)
        for (int k = 0; k < count_i; ++k)
        {
            const std::uint32_t j = js[k];
            const double ex = xi - x[j], ez = zi - z[j];
            const double r2 = ex * ex + ez * ez;
            double w, F;
            kernel.evaluate(std::sqrt(r2) + rTiny, w, F);
            if constexpr (GradientFactors::cached) Fi[k] = F;
            sumW += w;
            count += (r2 < support2);
            if constexpr (Filter::enabled) sumRhoW += w * rho[j];
        }
        f.V[i] = 1.0 / sumW;
        f.N[i] = count;
        if constexpr (Filter::enabled) f.rhoFiltered[i] = sumRhoW / sumW;
        if (P.type[i] == std::uint8_t(ParticleType::fluid)) nMax = std::max(nMax, count);
    }
    return nMax;
}

// The kernel gradient factor (dW/dr)/r of particle i's pairs, F[k] for neighbour js[k]
// (vectorised; r gets 1e-12 h so that coincident particles give a finite value).
template<class Kernel>
inline void gradientFactors(const Kernel& kernel, const double* __restrict x, const double* __restrict z, std::size_t i,
                            const std::uint32_t* __restrict js, int count, double* __restrict F)
{
    const double xi = x[i], zi = z[i], rTiny = 1e-12 * kernel.h;
#pragma omp simd
    for (int k = 0; k < count; ++k)
    {
        const std::uint32_t j = js[k];
        const double ex = xi - x[j], ez = zi - z[j];
        double w;
        kernel.evaluate(std::sqrt(ex * ex + ez * ez) + rTiny, w, F[k]);
    }
}

// Kernel gradient correction matrix L_i (physics.md eq. 14) from the moments
// M = - sum_j V_j F_ij r_ij (x) r_ij of a fluid particle with N_i neighbours, guarded:
// the identity where the support is not full or M is ill-conditioned.
inline CorrectionMatrix correctionFromMoments(const BonetLokCorrection& correction, double N, double Mxx, double Mxz,
                                              double Mzz)
{
    CorrectionMatrix L;
    const double det = Mxx * Mzz - Mxz * Mxz;
    if (N >= correction.minNeighbours && det > correction.minDeterminant)
    {
        L.xx = Mzz / det;
        L.xz = -Mxz / det;
        L.zz = Mxx / det;
    }
    return L;
}

// L_i of one particle from its pairs' gradient factors (the identity for boundary particles).
inline CorrectionMatrix correctionMatrix(const BonetLokCorrection& correction, const ParticleSet& P, const SphFields& f,
                                         std::size_t i, const std::uint32_t* js, const double* F, int count)
{
    if (P.type[i] != std::uint8_t(ParticleType::fluid)) return {};
    const double* x = P.x.data();
    const double* z = P.z.data();
    const double* V = f.V.data();
    double Mxx = 0, Mxz = 0, Mzz = 0;
    for (int k = 0; k < count; ++k)
    {
        const std::uint32_t j = js[k];
        const double ex = x[i] - x[j], ez = z[i] - z[j];
        const double s = -V[j] * F[k];
        Mxx += s * ex * ex;
        Mxz += s * ex * ez;
        Mzz += s * ez * ez;
    }
    return correctionFromMoments(correction, double(f.N[i]), Mxx, Mxz, Mzz);
}

// L_i of every particle (the force pass builds each from the moments it sums along
// with the forces; this is for inspecting them).
template<class Kernel>
std::vector<CorrectionMatrix> correctionMatrices(const Kernel& kernel, const BonetLokCorrection& correction,
                                                 const NeighbourList& nl, const ParticleSet& P, const SphFields& f)
{
    std::vector<CorrectionMatrix> L(P.size());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        std::uint32_t js[NeighbourList::maxNeighbours];
        double F[NeighbourList::maxNeighbours];
        const int count = nl.gather(i, js);
        gradientFactors(kernel, P.x.data(), P.z.data(), i, js, count, F);
        L[i] = correctionMatrix(correction, P, f, i, js, F, count);
    }
    return L;
}

// Continuity and momentum (physics.md eqs. 10-13):
//   drho_i/dt = sum_j m_j v_ij . grad~_i W_ij
//   dv_i/dt   = - sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad~_i W_ij + g
// with grad~ = L_i grad when the correction is on (L_i computed here, from the same
// gradient factors). Fluid particles get both; boundary particles of the dynamic wall
// treatment get the continuity equation only.
template<class GradientFactors = ComputedGradientFactors, class Kernel, class Correction, class Viscosity,
         class Diffusion>
void forces(const Kernel& kernel, const Correction& correction, const Viscosity& viscosity,
            const Diffusion& diffusion, const NeighbourList& nl, const ParticleSet& P, SphFields& f,
            double gx, double gz, bool boundaryContinuity)
{
    const std::size_t n = P.size();
    const double* x = P.x.data();
    const double* z = P.z.data();
    const double* u = P.u.data();
    const double* w = P.w.data();
    const double* rho = P.rho.data();
    const double* m = P.mass.data();
    const double* V = f.V.data();
    // The velocity the viscous term sees: the walls' ghost velocity where there is one.
    const double* uv = f.uVisc.empty() ? u : f.uVisc.data();
    const double* wv = f.wVisc.empty() ? w : f.wVisc.data();
    const double* c = f.c.data();
    if constexpr (Viscosity::needsSoundSpeed)
        if (f.c.size() != n) throw std::logic_error("forces: the viscosity needs sound speeds, SphFields has none");
    const std::uint8_t* type = P.type.data();
    double* pOverRho2 = f.pOverRho2.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) pOverRho2[i] = P.p[i] / (rho[i] * rho[i]);

    // One neighbour loop, instantiated for fluid particles (continuity and momentum)
    // and for boundary particles (continuity only), so the pair loop has no type test.
    const auto interact = [&]<bool Fluid>(std::size_t i) {
        std::uint32_t js[NeighbourList::maxNeighbours];
        const int count = nl.gather(i, js);
        double computedF[GradientFactors::cached ? 1 : NeighbourList::maxNeighbours];
        const double* Fs = computedF;
        if constexpr (GradientFactors::cached) Fs = f.pairGradFactor.data() + nl.offset(i);
        else gradientFactors(kernel, x, z, i, js, count, computedF);
        // L_i is the same for all of i's pairs, so the pairs are summed with the plain
        // gradient g_ij = F_ij r_ij and L_i applied to the sums, in the same loop that
        // sums the moments L_i is made of:
        //   drho_i/dt = sum_j m_j v_ij . L g_ij = Lxx Sxx + Lxz Sxz + Lzz Szz,
        //     Sxx = sum m_j u_ij gx, Szz = sum m_j w_ij gz, Sxz = sum m_j (u_ij gz + w_ij gx)
        //   dv_i/dt   = L sum_j (-m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) g_ij) + g
        // (boundary particles keep the identity).
        constexpr bool corrected = Correction::enabled && Fluid;
        const double xi = x[i], zi = z[i], ui = u[i], wi = w[i], rhoI = rho[i], pI = pOverRho2[i];
        double sXX = 0, sXZ = 0, sZZ = 0, diffused = 0, accX = 0, accZ = 0, mXX = 0, mXZ = 0, mZZ = 0;
        for (int k = 0; k < count; ++k)
        {
            const std::uint32_t j = js[k];
            const double ex = xi - x[j], ez = zi - z[j];
            const double F = Fs[k];
            const double gX = F * ex, gZ = F * ez;
            const double du = ui - u[j], dw = wi - w[j], mj = m[j];
            sXX += mj * du * gX;
            sZZ += mj * dw * gZ;
            if constexpr (corrected)
            {
                sXZ += mj * (du * gZ + dw * gX);
                const double sV = -V[j] * F;
                mXX += sV * ex * ex;
                mXZ += sV * ex * ez;
                mZZ += sV * ez * ez;
            }
            if constexpr (Fluid)
            {
                if constexpr (Diffusion::enabled)
                    if (type[j] == std::uint8_t(ParticleType::fluid))
                        diffused += diffusion.coefficient * V[j] * (rhoI - rho[j] - diffusion.hydrostatic(z[j] - zi)) * F;
                PairState s{(uv[i] - uv[j]) * ex + (wv[i] - wv[j]) * ez, ex * ex + ez * ez, rhoI, rho[j], 0, 0};
                if constexpr (Viscosity::needsSoundSpeed) { s.cI = c[i]; s.cJ = c[j]; }
                const double coef = mj * (pI + pOverRho2[j] + viscosity.Pi(s));
                accX -= coef * gX;
                accZ -= coef * gZ;
            }
        }
        CorrectionMatrix L;
        if constexpr (corrected) L = correctionFromMoments(correction, double(f.N[i]), mXX, mXZ, mZZ);
        f.drhodt[i] = L.xx * sXX + L.xz * sXZ + L.zz * sZZ + diffused;
        applyCorrection(L.xx, L.xz, L.zz, accX, accZ);
        f.ax[i] = Fluid ? accX + gx : 0.0;
        f.az[i] = Fluid ? accZ + gz : 0.0;
    };

#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (type[i] == std::uint8_t(ParticleType::fluid)) interact.template operator()<true>(i);
        else if (boundaryContinuity) interact.template operator()<false>(i);
        else f.drhodt[i] = f.ax[i] = f.az[i] = 0.0;
    }
}

} // namespace swf::pairPasses
