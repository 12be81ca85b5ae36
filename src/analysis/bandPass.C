#include "bandPass.H"

#include <fftw3.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace swf {

namespace {
struct FftwFree { void operator()(void* p) const { fftw_free(p); } };
struct PlanFree { void operator()(fftw_plan p) const { fftw_destroy_plan(p); } };
using PlanPtr = std::unique_ptr<std::remove_pointer_t<fftw_plan>, PlanFree>;

// 0 at s = 0, 1 at s = 1, smooth (C1) in between.
double raisedCosine(double s) { return 0.5 * (1.0 - std::cos(std::numbers::pi * s)); }
} // namespace

double bandPassGain(double f, double fLow, double fHigh)
{
    f = std::fabs(f);
    if (fLow > 0.0) {
        if (f < 0.5 * fLow) return 0.0;
        if (f < fLow) return raisedCosine((f - 0.5 * fLow) / (0.5 * fLow));
    }
    if (f <= fHigh) return 1.0;
    if (f < 1.5 * fHigh) return raisedCosine((1.5 * fHigh - f) / (0.5 * fHigh));
    return 0.0;
}

std::vector<double> bandPass(std::span<const double> x, double dt, double fLow, double fHigh)
{
    if (x.size() < 4) throw std::invalid_argument("swf analysis: a band-pass needs at least 4 samples");
    if (!(dt > 0.0)) throw std::invalid_argument("swf analysis: the time step must be positive");
    if (!(fLow >= 0.0 && fHigh > fLow)) throw std::invalid_argument("swf analysis: the band needs 0 <= fLow < fHigh");
    const std::size_t n = x.size(), m = 2 * n;
    std::unique_ptr<double, FftwFree> buffer(static_cast<double*>(fftw_malloc(sizeof(double) * m)));
    std::unique_ptr<fftw_complex, FftwFree> spectrum(static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (m / 2 + 1))));
    if (!buffer || !spectrum) throw std::runtime_error("swf analysis: fftw_malloc failed");
    PlanPtr forward(fftw_plan_dft_r2c_1d(static_cast<int>(m), buffer.get(), spectrum.get(), FFTW_ESTIMATE));
    PlanPtr backward(fftw_plan_dft_c2r_1d(static_cast<int>(m), spectrum.get(), buffer.get(), FFTW_ESTIMATE));
    if (!forward || !backward) throw std::runtime_error("swf analysis: FFTW could not make a plan");

    for (std::size_t i = 0; i < n; ++i) {
        buffer.get()[i] = x[i];
        buffer.get()[m - 1 - i] = x[i];
    }
    fftw_execute(forward.get());
    const double df = 1.0 / (static_cast<double>(m) * dt);
    for (std::size_t k = 0; k <= m / 2; ++k) {
        const double g = bandPassGain(static_cast<double>(k) * df, fLow, fHigh) / static_cast<double>(m);
        spectrum.get()[k][0] *= g;
        spectrum.get()[k][1] *= g;
    }
    fftw_execute(backward.get());   // c2r destroys its input; it is not used again
    return std::vector<double>(buffer.get(), buffer.get() + n);
}

} // namespace swf
