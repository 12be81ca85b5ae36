#pragma once
// Particles on disk, for ParaView and for restart:
//   <case>/<time>/particles.vtp   VTK XML PolyData, appended raw binary, zlib, UInt64 header,
//                                 one vertex cell per point; points (x, 0, z) in Float64;
//                                 point data: velocity (3 comps, Float64), rho, p, mass, x0, z0 (Float64),
//                                 id (Int64), type (UInt8), bodyId (Int32); field data:
//                                 time, dx, bodyNames (string array).
//   <case>/<caseName>.pvd         collection of every written time, rewritten atomically.
// A time is written into "<time>.tmp.<pid>/" then renamed, so a crash never leaves a half
// time folder. Reading back gives bit-identical arrays.

#include <filesystem>
#include <functional>
#include <string>

#include "particleSet.H"

namespace swf {

// Write `particles` into caseDir/timeName/particles.vtp and update the .pvd.
// `extra`, if given, is called with the temporary folder (caseDir/timeName.tmp.<pid>/) after
// particles.vtp is in it and before the folder is renamed into place, so callers can add
// files (e.g. uniform/time for restart) that appear atomically with the particles.
// An existing caseDir/timeName is replaced as a whole.
void writeParticleTime(const std::filesystem::path& caseDir, const std::string& timeName, double time,
                       const ParticleSet& particles,
                       const std::function<void(const std::filesystem::path& tmpFolder)>& extra = {});

// Read caseDir/timeName/particles.vtp. Throws FatalError naming the file, or a missing array.
ParticleSet readParticleTime(const std::filesystem::path& caseDir, const std::string& timeName,
                             double* time = nullptr);

// Low level: one .vtp file.
void writeParticlesVtp(const std::filesystem::path& file, const ParticleSet& particles, double time);
ParticleSet readParticlesVtp(const std::filesystem::path& file, double* time = nullptr);

// <case>/<caseName>.pvd, absolute (caseName: the case folder's name, also for ".").
std::filesystem::path pvdFile(const std::filesystem::path& caseDir);

// Rewrite <case>/<caseName>.pvd from the time folders that hold particles.vtp.
void updatePvd(const std::filesystem::path& caseDir);

} // namespace swf
