#pragma once
// Number density and volume (physics.md eq. 14 and the free-surface count of eq. 16),
// a term of the kernel-sum pass (pairLoop.H):
//   V_i = 1 / sum_j W_ij,   N_i = #{ j : r_ij < support }     (self term included in both)

#include <cstdint>

#include "gradientCorrection.H"
#include "pairLoop.H"

namespace swf {

struct NumberDensityTerm
{
    static constexpr int sums = 2;     // sum_j W_ij, N_i
    double W0 = 0, support2 = 0;
    double* V = nullptr;
    std::uint32_t* N = nullptr;

    struct Local
    {
        double W0, support2;
        void start(double* s) const { s[0] = W0; s[1] = 1; }
        void pair(double* s, const Pair& p) const
        {
            s[0] += p.W;
            s[1] += p.r2 < support2 ? 1.0 : 0.0;
        }
    };
    Local at(std::size_t) const { return {W0, support2}; }
    void finish(std::size_t i, const double* s, const CorrectionMatrix&) const
    {
        V[i] = 1.0 / s[0];
        N[i] = std::uint32_t(s[1]);
    }
};

} // namespace swf
