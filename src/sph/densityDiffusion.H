#pragma once
// Density diffusion in the continuity equation (not in the paper; an option for
// stability), chosen in system/sphSchemes:
//
//   densityDiffusion { type none; }                    // the paper: no diffusive term
//   densityDiffusion { type fourtakas; delta 0.1; }
//
// fourtakas (Molteni & Colagrossi 2009, with the hydrostatic correction of Fourtakas,
// Dominguez, Vacondio & Rogers 2019), added to drho_i/dt for fluid-fluid pairs:
//   D_i = 2 delta h c0 sum_j V_j [ (rho_i - rho_j) - (rho_i - rho_j)^H ] (dW/dr)/r_ij
//   (rho_i - rho_j)^H = rho0 [ (1 + rho0 g (z_j - z_i)/B)^(1/gamma) - 1 ]   (still water)
// It removes the high-frequency density noise that the Shepard filter only averages,
// and is zero for a hydrostatic density field.

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace swf {

struct NoDensityDiffusion
{
    static constexpr const char* typeName = "none";
    static constexpr bool enabled = false;
};

struct FourtakasDensityDiffusion
{
    static constexpr const char* typeName = "fourtakas";
    static constexpr bool enabled = true;
    double delta = 0.1;
    double coefficient = 0;      // 2 delta h c0, set by the solver
    double rho0 = 1000, gOverB = 0, invGamma = 1.0 / 7.0;   // g rho0 / B and 1/gamma

    // Hydrostatic density difference rho_i - rho_j for a height difference z_j - z_i.
    double hydrostatic(double zjMinusZi) const
    {
        // Linearised (1 + x)^(1/gamma) - 1 ~ x/gamma: |x| < 1 % in any tank that
        // respects the compressibility limit; exact to O(x^2).
        const double x = gOverB * zjMinusZi;
        return rho0 * x * invGamma * (1.0 - 0.5 * (invGamma - 1.0) * (-x));
    }
};

// The diffusive term as a term of the force pass (pairLoop.H), added to drho_i/dt after
// the continuity term; fluid-fluid pairs only (isFluid_j = 1 for fluid, 0 otherwise, a
// factor rather than a branch). A null term when the diffusion is off.
template<class Diffusion>
struct DensityDiffusionTerm
{
    static constexpr int sums = Diffusion::enabled ? 1 : 0;
    Diffusion diffusion;
    const double* rho = nullptr;
    const double* V = nullptr;
    const double* z = nullptr;
    const double* isFluid = nullptr;
    double* drhodt = nullptr;

    struct Local
    {
        const DensityDiffusionTerm& t;
        double rhoI, zi;
        void start(double* s) const
        {
            if constexpr (Diffusion::enabled) s[0] = 0;
        }
        template<class P>
        void pair(double* s, const P& p) const
        {
            if constexpr (Diffusion::enabled)
            {
                const std::uint32_t j = p.j;
                s[0] += t.diffusion.coefficient * t.V[j] * (rhoI - t.rho[j] - t.diffusion.hydrostatic(t.z[j] - zi)) *
                        p.F * t.isFluid[j];
            }
        }
    };
    Local at(std::size_t i) const { return {*this, rho[i], z[i]}; }
    template<class L>
    void finish(std::size_t i, const double* s, const L&) const
    {
        if constexpr (Diffusion::enabled) drhodt[i] += s[0];
    }
};

} // namespace swf
