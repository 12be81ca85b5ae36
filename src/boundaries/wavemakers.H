#pragma once
// The wavemakers of constant/waveProperties, chosen by `type` in its `wavemaker` dictionary.
// A plain registry: one line per type here, nothing registered by static initialisers.

#include <memory>

#include "bodyMotion.H"

namespace swf {

// Builds the motion named by dict's `type` (flap); an unknown type lists the valid ones.
std::unique_ptr<BodyMotion> makeWavemaker(const ParticleSet& particles, const Dictionary& dict, double g);

} // namespace swf
