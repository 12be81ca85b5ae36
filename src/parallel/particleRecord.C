#include "particleRecord.H"

#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace swf {

static_assert(std::is_trivially_copyable_v<ParticleRecord> && std::is_trivially_copyable_v<GhostState>);

// ParticleSet's members: 15 per-particle arrays, bodyNames, dx and the two flags
// (broadcastSetData). Another member changes its size: pack it below (and in GhostState if
// it changes within a step), then update this.
namespace {
struct ParticleSetMembers
{
    std::vector<double> arrays[15];
    std::vector<std::string> bodyNames;
    double dx;
    bool holdsGhostOffsets;
    bool holdsContinuityCorrectionMean;
};
} // namespace
static_assert(sizeof(ParticleSet) == sizeof(ParticleSetMembers),
              "ParticleSet gained or lost a member: update ParticleRecord::of and writeTo");

ParticleRecord ParticleRecord::of(const ParticleSet& P, std::size_t i)
{
    ParticleRecord r;
    std::memset(&r, 0, sizeof r);    // padding too: the bytes sent are deterministic
    r.x = P.x[i]; r.z = P.z[i]; r.u = P.u[i]; r.w = P.w[i];
    r.rho = P.rho[i]; r.p = P.p[i]; r.mass = P.mass[i]; r.x0 = P.x0[i]; r.z0 = P.z0[i];
    r.id = P.id[i]; r.bodyId = P.bodyId[i]; r.type = P.type[i];
    if (P.hasGhostOffsets()) { r.ghostOffsetX = P.ghostOffsetX[i]; r.ghostOffsetZ = P.ghostOffsetZ[i]; }
    if (P.holdsContinuityCorrectionMean) r.continuityCorrectionMean = P.continuityCorrectionMean[i];
    return r;
}

void ParticleRecord::writeTo(ParticleSet& P, std::size_t i) const
{
    P.x[i] = x; P.z[i] = z; P.u[i] = u; P.w[i] = w;
    P.rho[i] = rho; P.p[i] = p; P.mass[i] = mass; P.x0[i] = x0; P.z0[i] = z0;
    P.id[i] = id; P.bodyId[i] = bodyId; P.type[i] = type;
    if (P.hasGhostOffsets()) { P.ghostOffsetX[i] = ghostOffsetX; P.ghostOffsetZ[i] = ghostOffsetZ; }
    if (P.holdsContinuityCorrectionMean) P.continuityCorrectionMean[i] = continuityCorrectionMean;
}

} // namespace swf
