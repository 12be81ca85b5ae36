#pragma once
// Where the pair passes get each pair's kernel gradient factor F_ij = (dW/dr)/r,
// chosen in system/sphSchemes:
//
//   neighbourList { cacheGradientFactors yes; }      // yes (default) | no
//
// yes: the kernel-sum pass, which needs r_ij anyway, stores F_ij for every pair of the
//      neighbour list (8 B per pair: about 440 B per particle at the 4.3 dx radius of
//      both presets) and the force pass reads it.
// no:  the force pass computes F_ij again; nothing is stored per pair. About 15-20 %
//      more time per step on the paper's case, less than half the memory: 380 against
//      825 B per particle at 1 M particles (README, "Speed: the paper's case").

#include <variant>

namespace swf {

struct ComputedGradientFactors
{
    static constexpr const char* typeName = "computed where used";
    static constexpr bool cached = false;
};

struct CachedGradientFactors
{
    static constexpr const char* typeName = "cached per pair";
    static constexpr bool cached = true;
};

using GradientFactorChoice = std::variant<CachedGradientFactors, ComputedGradientFactors>;

} // namespace swf
