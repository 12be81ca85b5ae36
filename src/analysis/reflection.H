#pragma once
// Two-gauge separation of incident and reflected regular waves
// (Goda & Suzuki 1976, "Estimation of incident and reflected waves in random
// wave experiments", Proc. 15th ICCE).

#include <complex>
#include <span>
#include <string>

#include "windowedDtft.H"

namespace swf {

struct ReflectionAnalysis
{
    double frequency = 0;              // [Hz]
    double waveNumber = 0;             // k [rad/m]
    double spacing = 0;                // Delta l = x2 - x1 [m]
    double spacingOverWavelength = 0;  // Delta l / lambda = k Delta l / (2 pi)
    // Complex amplitudes at gauge 1 (phase convention of windowedDtft.H):
    //   eta(x, t) = Re( I e^{i(wt - k(x - x1))} + R e^{i(wt + k(x - x1))} )
    std::complex<double> incident, reflected;
    double incidentAmplitude = 0;      // a_I = |I|
    double reflectedAmplitude = 0;     // a_R = |R|
    double reflectionCoefficient = 0;  // K_r = a_R / a_I
    // |sin k Delta l| small: Delta l within 0.05 lambda of a multiple of lambda/2.
    bool nearSingular = false;
    // Outside Goda & Suzuki's recommended 0.05 < Delta l / lambda < 0.45.
    bool outsideGodaRange = false;
    std::string warning;               // empty when neither flag is set
};

// From the complex amplitudes Z1, Z2 of the two gauges at one frequency
// (incident waves travel towards +x, gauge 2 at x1 + spacing):
//   Z1 = I + R,  Z2 = I e^{-ik Dl} + R e^{ik Dl}
//   I = (Z1 e^{ik Dl} - Z2) / (2i sin k Dl),  R = (Z2 - Z1 e^{-ik Dl}) / (2i sin k Dl).
// Throws when sin(k Dl) is exactly 0.
ReflectionAnalysis separateIncidentReflected(std::complex<double> z1, std::complex<double> z2,
                                             double k, double spacing, double frequency = 0.0);

// From two uniformly sampled, simultaneous gauge series: Z1, Z2 from the
// windowed least-squares sinusoid fit at f (the windowed DTFT of spectrum.H), then the above.
ReflectionAnalysis separateIncidentReflected(std::span<const double> eta1, std::span<const double> eta2,
                                             double dt, double k, double spacing, double frequency,
                                             WindowType window = WindowType::hann);

} // namespace swf
