#pragma once
// Separation of incident and reflected waves:
//  - two gauges, one frequency (regular waves): Goda & Suzuki 1976, "Estimation of
//    incident and reflected waves in random wave experiments", Proc. 15th ICCE;
//  - three gauges, every frequency of a spectrum (irregular waves): Mansard & Funke 1980,
//    "The measurement of incident and reflected spectra using a least squares method",
//    Proc. 17th ICCE, pp. 154-172.

#include <complex>
#include <functional>
#include <span>
#include <string>
#include <vector>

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

// -- Three gauges, irregular waves (Mansard & Funke 1980) -----------------------------

// At each frequency the complex amplitudes Z_p of gauges p = 1..3 at x_p are fitted in
// the least-squares sense by (x_p' = x_p - x_1; the convention of ReflectionAnalysis)
//   Z_p = I e^{-i k x_p'} + R e^{i k x_p'},
// whose normal equations are
//   [ 3        S  ] [I]   [ sum Z_p e^{ i k x_p'} ]
//   [ conj(S)  3  ] [R] = [ sum Z_p e^{-i k x_p'} ],   S = sum e^{2 i k x_p'},
// singular when every spacing is a multiple of lambda/2 (|S| = 3). conditioning =
// det / 9 = 1 - |S|^2/9 in [0, 1]; Mansard & Funke's spacing rule (x_12 = lambda_p/10,
// lambda_p/6 < x_13 < lambda_p/3, x_13 != lambda_p/5, 3 lambda_p/10) keeps it away from 0
// around the peak. Z_p are the Hann-windowed FFTs of the Welch segments (waveSpectrum.H),
// and |I|^2, |R|^2 are averaged over the segments as the variance spectrum is.
struct ThreeGaugeReflection
{
    std::vector<double> frequency;         // f_k [Hz]
    std::vector<double> incident;          // S_I(f_k) [m^2/Hz]
    std::vector<double> reflected;         // S_R(f_k) [m^2/Hz]
    std::vector<double> conditioning;      // det / 9 at f_k (0: singular)
    std::vector<bool> used;                // inside the band and conditioning >= minConditioning
    double df = 0;
    std::size_t segments = 0, segmentLength = 0;
    double m0Incident = 0, m0Reflected = 0;   // over the used bins
    double Hm0Incident = 0, Hm0Reflected = 0; // 4 sqrt(m0)
    double reflectionCoefficient = 0;         // K_r = sqrt(m0_R / m0_I)
};

struct ThreeGaugeOptions
{
    std::size_t segmentLength = 0;   // Welch segments as in WelchOptions (0: 8 segments)
    std::size_t segments = 8;
    double overlap = 0.5;
    double fLow = 0.0, fHigh = 1e300;   // band for the moments [Hz]
    double minConditioning = 0.1;       // bins worse than this are left out of K_r
};

// eta[p] sampled every dt, simultaneous, of equal length; x[p] gauge positions [m] (the
// incident waves travel towards +x); waveNumber(f) gives k [rad/m] at f [Hz] (the
// dispersion relation at the tank's depth). Throws std::invalid_argument for bad input
// or when no bin in the band is usable.
ThreeGaugeReflection separateIncidentReflectedSpectra(const std::vector<std::span<const double>>& eta,
                                                      const std::vector<double>& x, double dt,
                                                      const std::function<double(double)>& waveNumber,
                                                      const ThreeGaugeOptions& options = {});

} // namespace swf
