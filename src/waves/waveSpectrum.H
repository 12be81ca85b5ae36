#pragma once
// Wave spectra and their discretisation into linear components.
//
// Pierson-Moskowitz (1964), written with the significant height Hs = Hm0 = 4 sqrt(m0)
// and the peak frequency fp = 1/Tp (Goda 2000, eq. 2.10 form; DNV-RP-C205 3.5.5):
//   S_PM(f) = 5/16 Hs^2 fp^4 f^-5 exp(-5/4 (fp/f)^4)            [m^2/Hz]
// whose m0 = Hs^2/16 exactly. JONSWAP (Hasselmann et al. 1973):
//   S_J(f) = C(gamma) S_PM(f) gamma^r,   r = exp(-(f - fp)^2 / (2 sigma^2 fp^2)),
//   sigma = sigmaA (f <= fp) | sigmaB (f > fp)
// with C(gamma) = m0(S_PM) / m0(S_PM gamma^r) computed by quadrature, so that Hs stays
// 4 sqrt(m0) for every gamma (instead of an approximation such as DNV's 1 - 0.287 ln gamma).
// gamma = 1 is Pierson-Moskowitz exactly (C = 1, gamma^r = 1).

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "waveModel.H"

namespace swf {

class WaveSpectrum
{
public:
    enum class Shape { JONSWAP, PiersonMoskowitz };

    // Hs [m], Tp [s] > 0; gamma >= 1; sigmaA, sigmaB > 0 (JONSWAP only).
    WaveSpectrum(Shape shape, double Hs, double Tp, double gamma = 3.3, double sigmaA = 0.07, double sigmaB = 0.09);

    double operator()(double f) const;    // S(f) [m^2/Hz], 0 for f <= 0

    Shape shape() const { return shape_; }
    std::string name() const { return shape_ == Shape::JONSWAP ? "JONSWAP" : "PiersonMoskowitz"; }
    double Hs() const { return Hs_; }
    double Tp() const { return Tp_; }
    double peakFrequency() const { return 1 / Tp_; }
    double gamma() const { return gamma_; }
    double normalisation() const { return C_; }    // C(gamma); 1 for Pierson-Moskowitz

private:
    Shape shape_;
    double Hs_, Tp_, gamma_, sigmaA_, sigmaB_, C_ = 1;
    double shapeFactor(double x) const;    // the PM shape times gamma^r at x = f/fp, for Hs = fp = 1
};

// Equally spaced component frequencies over a band, each on the grid m/duration so that
// a sea made of them repeats exactly after `duration` (and an FFT over that duration
// puts each component on one bin):
//   df = q / duration,  q = round((fMax - fMin) duration / N) >= 1,
//   f_n = (m + n q) / duration,  n = 0 .. N-1,  m = round((fMin + df/2) duration) >= 1,
// i.e. the centres of N bins of width df from about fMin. Throws std::invalid_argument
// if N bins of 1/duration do not fit in the band (the message gives the largest N).
struct ComponentGrid
{
    std::vector<double> f;    // [Hz]
    double df = 0;            // [Hz]
};
ComponentGrid componentFrequencies(double fMin, double fMax, int N, double duration);

// Reproducible uniform numbers in [0, 1): the standard's mt19937_64 (its output is
// fixed by the C++ standard) and 53 of its bits, so the same seed gives the same sea
// with every compiler and standard library.
class UniformSequence
{
public:
    explicit UniformSequence(std::uint64_t seed);
    double next();

private:
    std::mt19937_64 engine_;
};

} // namespace swf
