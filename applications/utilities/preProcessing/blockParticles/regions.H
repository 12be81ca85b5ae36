#pragma once
// The region types of system/blockParticlesDict, each a small generator of particles.
//
// Every region lives in `regions { <name> { type <type>; ... } }`; coordinates are
// (x z) pairs, or OpenFOAM vectors (x y z) whose y is ignored, multiplied by `scale`.
//
//   type fluidBox;      min (x z); max (x z);
//   type fluidPolygon;  points ((x z) ...);          closed automatically
//       Fluid particles sit on the lattice ((i+1/2) dx, (k+1/2) dx) inside the shape.
//
//   type wall;          outline ((x z) ...); layers 4; side right; extendStart no; extendEnd no;
//   type slope;         toe (x z); angle 21.8; length 3; layers 4; side right;
//   type body;          outline (...); layers 4; ...    as wall; a moving body named
//                       after the region (the wavemaker refers to it by that name)
//       Boundary particles fill `layers` rows on the `side` of the outline (right or
//       left when walking from its first point to its last), rows at (k+1/2) dx from
//       the outline and dx apart along it, so the outline is the wall surface and the
//       fluid's first row, dx/2 inside, sees the wall at the lattice spacing.
//       Each segment fills the part of the band that is closest to it, so joints and
//       the beach toe have no gaps and no clumps. extendStart/extendEnd prolong the
//       outline by layers*dx, to seal a corner against a neighbouring region.
//
// Fluid particles closer than 0.75 dx to any boundary particle are removed: no fluid
// particle sits inside a wall, and none nearer to one than the lattice allows
// (0.75 dx keeps the lattice row at dx/2 from a flat wall, at distance dx from its first layer).

#include <array>
#include <string>
#include <vector>

#include "dictionary.H"
#include "particleSet.H"

namespace swf::blockParticles {

using Point = std::array<double, 2>;   // (x, z)

struct GeneratedRegion
{
    std::string name;
    std::string type;
    ParticleType particleType = ParticleType::fluid;
    std::vector<Point> points;
    int line = 0;                        // line of the region in the dictionary
};

// Reads one region and generates its particles (lengths already scaled; dx in metres).
GeneratedRegion generateRegion(const Dictionary& regionDict, const std::string& name,
                               double scale, double dx);

// Names of the valid region types, for messages.
const std::vector<std::string>& regionTypes();

} // namespace swf::blockParticles
