#pragma once
// Density filter applied to the half-step densities (physics.md eqs. 15 and 18),
// chosen in system/sphSchemes:
//
//   densityFilter { type shepard; }     // or: type none;
//
// shepard: rho^_i = sum_j rho_j W_ij / sum_j W_ij, self term included (number-density
// Shepard interpolation, as the paper writes it). It keeps a constant field exactly.

#include <cstddef>

namespace swf {

struct NoDensityFilter
{
    static constexpr const char* typeName = "none";
    static constexpr bool enabled = false;
};

struct ShepardDensityFilter
{
    static constexpr const char* typeName = "shepard";
    static constexpr bool enabled = true;
};

// The filter as a term of the kernel-sum pass (pairLoop.H): sum_j rho_j W_ij and
// sum_j W_ij (self included), rho^_i = their ratio.
struct ShepardFilterTerm
{
    static constexpr int sums = 2;
    double W0 = 0;
    const double* rho = nullptr;
    double* rhoFiltered = nullptr;

    struct Local
    {
        const double* __restrict rho;
        double W0, rhoI;
        void start(double* s) const { s[0] = W0 * rhoI; s[1] = W0; }
        template<class P>
        void pair(double* s, const P& p) const
        {
            s[0] += p.W * rho[p.j];
            s[1] += p.W;
        }
    };
    Local at(std::size_t i) const { return {rho, W0, rho[i]}; }
    template<class L>
    void finish(std::size_t i, const double* s, const L&) const { rhoFiltered[i] = s[0] / s[1]; }
};

} // namespace swf
