#pragma once
// One particle as bytes: every field of a ParticleSet slot, for migration and halo
// copies between ranks (same machine type on every rank, as MPI_BYTE assumes).
//
// A member added to ParticleSet stops the build here (particleRecord.C) until it is
// packed, so no field is silently left behind when a particle changes rank.

#include <cstddef>
#include <cstdint>

#include "particleSet.H"

namespace swf {

struct ParticleRecord
{
    double x, z, u, w, rho, p, mass, x0, z0;
    double ghostOffsetX, ghostOffsetZ;     // 0 when the set holds no ghost offsets
    double continuityCorrectionMean;       // 0 when the set holds none
    std::int64_t id;
    std::int32_t bodyId;
    std::uint8_t type;

    static ParticleRecord of(const ParticleSet& P, std::size_t i);
    // Writes this record into slot i (which must exist).
    void writeTo(ParticleSet& P, std::size_t i) const;
};

// The state a halo refresh sends: what moves and changes within a step. id, type,
// bodyId, x0 and z0 are fixed between neighbour searches.
struct GhostState
{
    double x, z, u, w, rho, p, mass;

    static GhostState of(const ParticleSet& P, std::size_t i)
    {
        return {P.x[i], P.z[i], P.u[i], P.w[i], P.rho[i], P.p[i], P.mass[i]};
    }
    void writeTo(ParticleSet& P, std::size_t i) const
    {
        P.x[i] = x; P.z[i] = z; P.u[i] = u; P.w[i] = w; P.rho[i] = rho; P.p[i] = p; P.mass[i] = mass;
    }
};

} // namespace swf
