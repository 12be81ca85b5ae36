#pragma once
// Where the pair passes get each pair's kernel gradient factor F_ij = (dW/dr)/r,
// chosen in system/sphSchemes:
//
//   neighbourList { cacheGradientFactors auto; }     // auto (default) | yes | no
//
// yes:  the kernel-sum pass, which needs r_ij anyway, stores F_ij for every pair of the
//       neighbour list (8 B per pair: about 440 B per particle at the 4.3 dx radius of
//       both presets) and the force pass reads it.
// no:   the force pass computes F_ij again; nothing is stored per pair: less than half
//       the memory (356 against 802 B per particle at 1 M particles).
// auto: yes up to autoCacheParticles, no above. Measured on the paper's case, 2 threads
//       (README, "Speed: the paper's case"): the cache saves 12 % of a step at 66 k
//       particles, 9 % at 0.26 and 0.51 M, nothing at 1 M, where reading 440 MB of cache
//       per pass costs what computing it does.

#include <cstddef>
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

inline constexpr std::size_t autoCacheParticles = 750000;

} // namespace swf
