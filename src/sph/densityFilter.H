#pragma once
// Density filter applied to the half-step densities (physics.md eqs. 15 and 18),
// chosen in system/sphSchemes:
//
//   densityFilter { type shepard; }     // or: type none;
//
// shepard: rho^_i = sum_j rho_j W_ij / sum_j W_ij, self term included (number-density
// Shepard interpolation, as the paper writes it). It keeps a constant field exactly.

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

} // namespace swf
