#pragma once
// Waves made from a spectrum (waveSpectrum.H): an irregular sea and a focused group.
//
// Irregular sea, N linear components at the frequencies of componentFrequencies()
// (equal spacing df, a multiple of 1/duration, so the sea repeats after `duration`):
//   eta = sum a_n cos(k_n x - w_n t + phi_n),  phi_n uniform in [0, 2 pi) from `seed`,
//   deterministic amplitudes: a_n = sqrt(2 S(f_n) df)                 (the default)
//   random amplitudes:        a_n = sqrt(-2 S(f_n) df ln(1 - U_n))    (Rayleigh, E a_n^2 = 2 S df)
// The numbers are drawn in the order phi_0 [, U_0], phi_1 [, U_1], ...
//
//   waveModel
//   {
//       type           irregular;
//       spectrum       JONSWAP;        // JONSWAP | PiersonMoskowitz
//       Hs             0.05;           // significant height Hm0 = 4 sqrt(m0) [m]
//       Tp             1.2;            // peak period [s]
//       gamma          3.3;            // peak enhancement (JONSWAP; default 3.3; 1 = Pierson-Moskowitz)
//       sigmaA         0.07;           // JONSWAP widths below and above the peak (defaults)
//       sigmaB         0.09;
//       frequencyBand  (0.5 2.5);      // [fMin fMax] in units of fp (default)
//       duration       100;            // [s], at least the run; the sea repeats after it
//       components     100;            // N (default: every 1/duration in the band)
//       seed           1;              // the random phases (default 1)
//       amplitudes     deterministic;  // deterministic | random
//       allowBreaking  no;             // yes: accept Hs/lambda_p beyond Miche's limit
//   }
//
// Focused group (NewWave; Tromans, Anaturk & Hagemeijer 1991): the linear crest of the
// spectrum's shape focused at x_f and t_f,
//   a_n = A S(f_n) / sum_m S(f_m),   phi_n = w_n t_f - k_n x_f,
// so eta(x_f, t_f) = sum a_n = A and eta(x_f, t_f + tau) = eta(x_f, t_f - tau).
//
//   waveModel
//   {
//       type           focused;
//       spectrum       JONSWAP;   Tp 1.2;   gamma 3.3;   // the shape (Hs is not needed)
//       crestAmplitude 0.04;           // A [m], the linear crest at the focus
//       focusPosition  3;              // x_f [m] from the paddle's rest position
//       focusTime      12;             // t_f [s]
//       frequencyBand  (0.5 2.5);  duration 100;  components 100;   // as above
//       allowBreaking  no;             // yes: accept 2A/lambda_p beyond Miche's limit
//   }
//
// The target spectrum (targetSpectrum()) is S(f_n) of the irregular sea, and for the
// focused group the spectrum its components carry, a_n^2 / (2 df).

#include <cstdint>
#include <memory>

#include "waveSpectrum.H"

namespace swf {

class Dictionary;

// The band, count and duration of the components.
struct SpectralGrid
{
    double fMin = 0, fMax = 0;   // [Hz]
    int components = 0;          // N; 0: every 1/duration in the band
    double duration = 0;         // [s]
};

class IrregularWave : public WaveModel
{
public:
    enum class Amplitudes { deterministic, random };

    IrregularWave(const WaveSpectrum& spectrum, const SpectralGrid& grid, double depth, double g,
                  std::uint64_t seed = 1, Amplitudes amplitudes = Amplitudes::deterministic);
    static std::unique_ptr<WaveModel> fromDictionary(const Dictionary& dict, double depth, double g);

    std::string type() const override { return "irregular"; }
    double period() const override { return spectrum_.Tp(); }
    double waveHeight() const override { return spectrum_.Hs(); }
    const WaveSpectrum& spectrum() const { return spectrum_; }
    double frequencyStep() const { return df_; }
    double duration() const { return duration_; }
    std::vector<SpectrumLine> targetSpectrum() const override;
    void report(std::ostream& os) const override;

private:
    WaveSpectrum spectrum_;
    double df_ = 0, duration_ = 0;
    std::uint64_t seed_;
    Amplitudes amplitudes_;
};

class FocusedWave : public WaveModel
{
public:
    FocusedWave(const WaveSpectrum& shape, const SpectralGrid& grid, double depth, double g, double crestAmplitude,
                double focusPosition, double focusTime);
    static std::unique_ptr<WaveModel> fromDictionary(const Dictionary& dict, double depth, double g);

    std::string type() const override { return "focused"; }
    double period() const override { return spectrum_.Tp(); }
    double waveHeight() const override { return 2 * crest_; }
    double crestAmplitude() const { return crest_; }
    double focusPosition() const { return xf_; }
    double focusTime() const { return tf_; }
    double frequencyStep() const { return df_; }
    std::vector<SpectrumLine> targetSpectrum() const override;
    void report(std::ostream& os) const override;

private:
    WaveSpectrum spectrum_;
    double df_ = 0, duration_ = 0, crest_, xf_, tf_;
};

} // namespace swf
