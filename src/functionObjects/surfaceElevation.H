#pragma once
// The free-surface elevation at a gauge, defined once for the solver's waveGauges and
// for probeWaves:
//
//   eta(x_g) = z* - stillWaterLevel,  z* the highest z where the SPH-interpolated fluid
//   fraction on the vertical through the gauge,
//       c(z) = sum_{j fluid} V W(|(x_g, z) - r_j|),   V = dx^2 (the volume at rest),
//   equals 1/2 (c is 1 inside the water and 0 above it).
//
// c is sampled from above the highest fluid particle downwards in steps of dx/4 and
// the crossing is interpolated linearly. A gauge with no fluid under it has no value.

#include <optional>
#include <vector>

#include "particleSet.H"
#include "sphSchemes.H"

namespace swf {

class SurfaceElevation
{
public:
    SurfaceElevation(const KernelChoice& kernel, double dx, double stillWaterLevel);

    // Surface height z* [m] at x = xGauge, or nothing if no fluid lies under the gauge.
    std::optional<double> surfaceHeight(const ParticleSet& particles, double xGauge) const;

    // eta = z* - stillWaterLevel for each gauge (NaN where there is no fluid).
    std::vector<double> elevations(const ParticleSet& particles, const std::vector<double>& xGauges) const;

    double stillWaterLevel() const { return stillWaterLevel_; }

private:
    KernelChoice kernel_;
    double dx_, stillWaterLevel_;
};

} // namespace swf
