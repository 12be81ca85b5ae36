#pragma once
// Wall treatment: how boundary particles (fixed walls and moving bodies) get the density
// and pressure that the fluid's forces read, chosen in system/sphSchemes:
//
//   wallTreatment { type dynamic; clampDensity yes; }    // dynamicWall.H (the paper)
//   wallTreatment { type adami; }                        // adamiWall.H
//   wallTreatment { type mdbc; clampDensity no; slip noSlip; }   // mdbcWall.H (English et al. 2022)
//
// Each type is one class and one line of the registry in sphSchemes.C. The solver asks
// it two questions when it builds the step and runs apply() as the `boundary` part of
// every evaluation of the rates, after the fluid's pressure and before the forces.
//
// A moving body may take a treatment of its own (wallsAndBodies.H):
//
//   wallTreatment { type dynamic; clampDensity no; bodies { type mdbc; clampDensity yes; } }
//
// each treatment then applies to its own set of boundary particles (BoundarySet).

#include <cstdint>
#include <memory>
#include <string>

#include "particleSet.H"

namespace swf {

class SphSolver;

// The boundary particles a treatment applies to: all of them, the fixed walls' or the
// moving bodies' (ParticleType wall / body).
enum class BoundarySet : std::uint8_t { all, walls, bodies };

// Boundary particle of type `type` in `set` (never a fluid particle).
inline bool inBoundarySet(BoundarySet set, std::uint8_t type)
{
    switch (set)
    {
        case BoundarySet::walls: return type == std::uint8_t(ParticleType::wall);
        case BoundarySet::bodies: return type == std::uint8_t(ParticleType::body);
        default: return type != std::uint8_t(ParticleType::fluid);
    }
}

class WallTreatment
{
public:
    virtual ~WallTreatment() = default;
    virtual std::string typeName() const = 0;
    // Boundary particles integrate the continuity equation (their density is state,
    // filtered and integrated as the fluid's).
    virtual bool integratesDensity() const = 0;
    // The fluid's viscous term sees a ghost velocity of the boundary particles
    // (SphFields::uVisc, wVisc) instead of their own.
    virtual bool ghostVelocities() const { return false; }
    // The fluid's continuity term reads a ghost velocity of its boundary neighbours
    // (SphFields::uDiv, wDiv, which hold the fluid's own velocity for fluid particles).
    virtual bool continuitySeesGhostVelocity() const { return false; }
    // The boundary particles need their ghost-node offsets (ParticleSet::ghostOffsetX/Z,
    // read from <time>/ghostOffset: ghostOffsetField.H).
    virtual bool needsGhostOffsets() const { return false; }
    // The same for these particles: a treatment of one set (wallsAndBodies.H) needs nothing
    // in a case without particles of that set.
    virtual bool needsGhostOffsetsFor(const ParticleSet&) const { return needsGhostOffsets(); }
    // Density and pressure (and ghost velocity) of the boundary particles of `set`; the
    // others are left as they are.
    virtual void apply(SphSolver& solver, BoundarySet set) const = 0;
    void apply(SphSolver& solver) const { apply(solver, BoundarySet::all); }
    // One line for the log.
    virtual std::string describe() const { return typeName(); }
};

} // namespace swf
