#pragma once
// Particles on disk, for ParaView and for restart:
//   <case>/<time>/particles.vtp   VTK XML PolyData, appended raw binary, zlib, UInt64 header,
//                                 one vertex cell per point; points (x, 0, z) in Float64;
//                                 point data: velocity (3 comps, Float64), rho, p, mass, z0 (Float64),
//                                 id (Int64), type (UInt8), bodyId (Int32); field data:
//                                 time, dx, bodyNames (string array).
//   <case>/<caseName>.pvd         collection of every written time, rewritten atomically.
// A time is written into "<time>.tmp/" then renamed, so a crash never leaves a half
// time folder. Reading back gives bit-identical arrays.

#include <filesystem>
#include <string>

#include "particleSet.H"

namespace swf {

// Write `particles` into caseDir/timeName/particles.vtp (plus any `extraFiles`
// already placed in the temporary folder by the caller) and update the .pvd.
void writeParticleTime(const std::filesystem::path& caseDir, const std::string& timeName, double time,
                       const ParticleSet& particles);

// Read caseDir/timeName/particles.vtp. Throws FatalError naming the file, or a missing array.
ParticleSet readParticleTime(const std::filesystem::path& caseDir, const std::string& timeName,
                             double* time = nullptr);

// Low level: one .vtp file.
void writeParticlesVtp(const std::filesystem::path& file, const ParticleSet& particles, double time);
ParticleSet readParticlesVtp(const std::filesystem::path& file, double* time = nullptr);

// Rewrite <case>/<caseName>.pvd from the time folders that hold particles.vtp.
void updatePvd(const std::filesystem::path& caseDir);

} // namespace swf
