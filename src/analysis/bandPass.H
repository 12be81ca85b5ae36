#pragma once
// Zero-phase band-pass of a uniformly sampled record in the frequency domain (FFTW):
// the record is extended by its mirror image (x_0 .. x_{N-1}, x_{N-1} .. x_0), so the
// periodic extension the DFT assumes has no jump at the ends, multiplied by
//   G(f) = 1 on [fLow, fHigh], raised-cosine tapers on [fLow/2, fLow] and
//   [fHigh, 3 fHigh/2], 0 elsewhere,
// and transformed back; the first N samples are returned. G is real, so no phase shift:
// crests and zero crossings stay where they are. The tapers are wide so that the filter's
// impulse response is short (a few 1/fLow): what the mirror's kink at the ends leaks
// into the band stays within about 4/fLow of the ends. fLow = 0 keeps the mean; fHigh at
// or above Nyquist keeps everything above fLow.

#include <span>
#include <vector>

namespace swf {

// Throws std::invalid_argument for fewer than 4 samples, dt <= 0 or not 0 <= fLow < fHigh.
std::vector<double> bandPass(std::span<const double> x, double dt, double fLow, double fHigh);

// The gain G(f) above.
double bandPassGain(double f, double fLow, double fHigh);

} // namespace swf
