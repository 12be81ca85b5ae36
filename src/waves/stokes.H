#pragma once
// Second-order Stokes waves and linear wave energy.

#include "dispersion.H"

namespace swf {

// Second-harmonic amplitude of a second-order Stokes wave of first-harmonic
// amplitude a (Dean & Dalrymple 1991, ch. 11; Fenton 1985):
//   eta = a cos(theta) + a2 cos(2 theta),
//   a2  = (k a^2 / 4) cosh(kd) (2 + cosh 2kd) / sinh^3(kd)
//       = (k a^2 / 4) (2 + sech^2 kd) / tanh^3 kd      (overflow-free form)
// Deep-water limit k a^2 / 2; grows like 3 a^2 / (4 k^2 d^3) in shallow water.
double stokesSecondHarmonicAmplitude(double amplitude, double k, double depth);

// Deep-water limit of the above: a2 = k a^2 / 2.
double stokesSecondHarmonicAmplitudeDeepWater(double amplitude, double k);

// Second-order Stokes surface elevation at phase theta = kx - omega t.
double stokesSecondOrderElevation(double amplitude, double k, double depth, double theta);

// Linear wave energy density (kinetic + potential, per unit surface area),
//   E = rho g H^2 / 8   [J/m^2]   (Dean & Dalrymple 1991, ch. 4; physics.md §4)
double linearEnergyDensity(double waveHeight, double rho = 1000.0, double g = defaultGravity);

} // namespace swf
