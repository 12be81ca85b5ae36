#pragma once
// Particles on disk, for ParaView and for restart:
//   <case>/<time>/particles.vtp   VTK XML PolyData, appended raw binary, zlib, UInt64 header,
//                                 one vertex cell per point; points (x, 0, z) in Float64;
//                                 point data: velocity (3 comps, Float64), rho, p, mass, x0, z0 (Float64),
//                                 id (Int64), type (UInt8), bodyId (Int32); field data:
//                                 time, dx, bodyNames (string array).
//   <case>/<time>/particles.pvtp  a parallel write (sphWaveFoam -parallel): a VTK parallel
//                                 PolyData file naming one piece per rank,
//   <case>/<time>/particles_<r>.vtp   rank r's particles, each piece a .vtp as above.
//   <case>/<caseName>.pvd         collection of every written time, rewritten atomically.
// A time is written into "<time>.tmp.<pid>/" then renamed, so a crash never leaves a half
// time folder. Reading back gives bit-identical arrays.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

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

// Read caseDir/timeName/particles.vtp, or all pieces of particles.pvtp concatenated in
// piece order (a parallel write). Throws FatalError naming the file, or a missing array.
ParticleSet readParticleTime(const std::filesystem::path& caseDir, const std::string& timeName,
                             double* time = nullptr);

// The time folder holds particles: particles.vtp, or the .pvtp of a parallel write.
bool hasParticles(const std::filesystem::path& caseDir, const std::string& timeName);

// -- Parallel writes --------------------------------------------------------------
// The .pvtp of a time folder, when the folder holds a parallel write ("" otherwise).
std::filesystem::path parallelParticleFile(const std::filesystem::path& caseDir, const std::string& timeName);
// The name of piece r in its folder: particles_<r>.vtp.
std::string pieceName(int r);
// Writes `file` (.pvtp) naming nPieces pieces particles_0.vtp ... (atomically).
void writeParticlesPvtp(const std::filesystem::path& file, int nPieces, bool continuityCorrectionMean = false);
// The pieces a .pvtp names, as paths in its folder; FatalError naming the file when it
// names none or one that is missing.
std::vector<std::filesystem::path> pvtpPieces(const std::filesystem::path& file);
// The pieces k with k mod nReaders == reader, concatenated (a restart on nReaders
// ranks reads every piece once; a rank may get none: then the set is empty, dx 0).
ParticleSet readParticlePieces(const std::filesystem::path& pvtp, int reader, int nReaders, double* time = nullptr);
// Appends `from`'s particles to `to` (bodyNames and dx are taken from `from` when `to` has none).
void appendParticles(ParticleSet& to, const ParticleSet& from);

// Low level: one .vtp file.
void writeParticlesVtp(const std::filesystem::path& file, const ParticleSet& particles, double time);
ParticleSet readParticlesVtp(const std::filesystem::path& file, double* time = nullptr);

// <case>/<caseName>.pvd, absolute (caseName: the case folder's name, also for ".").
std::filesystem::path pvdFile(const std::filesystem::path& caseDir);

// Rewrite <case>/<caseName>.pvd from the time folders that hold particles.vtp or particles.pvtp.
void updatePvd(const std::filesystem::path& caseDir);

} // namespace swf
