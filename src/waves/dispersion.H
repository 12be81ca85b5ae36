#pragma once
// Linear (Airy) wave dispersion relation and celerities.
//   omega^2 = g k tanh(k d)        (Dean & Dalrymple 1991, ch. 4)
// All functions take SI units; g defaults to the project's 9.81 m/s^2
// (physics.md §1). Invalid input (non-positive omega, k, d, T, lambda or g)
// throws std::invalid_argument: a silent NaN would poison a whole analysis.

namespace swf {

inline constexpr double defaultGravity = 9.81;   // physics.md §1

// k [rad/m] solving omega^2 = g k tanh(k d) for given omega and depth d.
// Safeguarded Newton on x = kd, started from Fenton & McKee (1990)
// x0 = y coth(y^(3/4))^(2/3), y = omega^2 d / g; converged to 1e-14 relative.
double waveNumber(double omega, double depth, double g = defaultGravity);

// k from the period T: omega = 2 pi / T, then waveNumber().
double waveNumberFromPeriod(double period, double depth, double g = defaultGravity);

// omega = sqrt(g k tanh(k d))  (the dispersion relation, forward direction).
double angularFrequency(double k, double depth, double g = defaultGravity);

// lambda = 2 pi / k(T, d).
double wavelengthFromPeriod(double period, double depth, double g = defaultGravity);

// T = 2 pi / omega(k = 2 pi / lambda, d).
double periodFromWavelength(double wavelength, double depth, double g = defaultGravity);

// Phase celerity c = omega / k = sqrt(g/k tanh(kd)).
double phaseCelerity(double k, double depth, double g = defaultGravity);

// n = c_g / c = 1/2 (1 + 2kd / sinh 2kd)  (Dean & Dalrymple 1991, ch. 4); written
// with exp(-2kd) so that it neither overflows in deep water nor loses digits.
double groupToPhaseRatio(double kd);

// Group celerity c_g = n c = c/2 (1 + 2kd / sinh 2kd).
double groupCelerity(double k, double depth, double g = defaultGravity);

// --- Limits (tanh(kd) -> 1 for kd >> 1; tanh(kd) -> kd for kd << 1) ---

// Deep water: k0 = omega^2 / g.
double deepWaterWaveNumber(double omega, double g = defaultGravity);
// Deep water: lambda0 = g T^2 / (2 pi).
double deepWaterWavelength(double period, double g = defaultGravity);
// Deep water: c0 = g T / (2 pi); c_g = c0 / 2.
double deepWaterCelerity(double period, double g = defaultGravity);
// Shallow water: c = c_g = sqrt(g d) (non-dispersive).
double shallowWaterCelerity(double depth, double g = defaultGravity);
// Shallow water: k = omega / sqrt(g d).
double shallowWaterWaveNumber(double omega, double depth, double g = defaultGravity);

} // namespace swf
