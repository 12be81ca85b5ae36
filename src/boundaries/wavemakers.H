#pragma once
// The wavemakers of constant/waveProperties, chosen by `type` in its `wavemaker`
// dictionary (one add() line each in wavemakers.C):
//
//   flap     a paddle hinged at any height (flapWavemaker.H)
//   piston   a paddle translating as a whole (pistonWavemaker.H)
//
// Each is driven by the wave model of the same dictionary (waveModels.H). A model made
// from a spectrum writes its target spectrum to
//   <case>/postProcessing/waveModel/targetSpectrum.dat
// (f, S_target, amplitude, phase; waveModel.H) when the dictionary is a case's
// constant/waveProperties.

#include <filesystem>
#include <memory>

#include "registry.H"
#include "wavemaker.H"

namespace swf {

// name -> factory(particles, the wavemaker dictionary, g).
using WavemakerRegistry = Registry<std::unique_ptr<Wavemaker>(const ParticleSet&, const Dictionary&, double)>;
const WavemakerRegistry& wavemakers();

// Builds the wavemaker named by dict's `type`; an unknown type lists the valid ones.
std::unique_ptr<BodyMotion> makeWavemaker(const ParticleSet& particles, const Dictionary& dict, double g);

// Where makeWavemaker writes the target spectrum of the case of `waveProperties`
// (<case>/constant/waveProperties), or "" when that file is not a case's.
std::filesystem::path targetSpectrumFile(const std::filesystem::path& waveProperties);

} // namespace swf
