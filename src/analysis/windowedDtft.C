#include "windowedDtft.H"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace swf {

std::vector<double> windowWeights(std::size_t n, WindowType type)
{
    std::vector<double> w(n, 1.0);
    if (type == WindowType::hann && n > 1) {
        const double scale = 2.0 * std::numbers::pi / static_cast<double>(n - 1);
        for (std::size_t i = 0; i < n; ++i) w[i] = 0.5 * (1.0 - std::cos(scale * static_cast<double>(i)));
    }
    return w;
}

WindowedSeries::WindowedSeries(std::span<const double> x, double dt, WindowType window, bool fitMean, double tStart)
    : x_(x.begin(), x.end()), w_(windowWeights(x.size(), window)), dt_(dt), tStart_(tStart), fitMean_(fitMean)
{
    if (x.size() < 4) throw std::invalid_argument("swf analysis: a series needs at least 4 samples");
    if (!(dt > 0.0)) throw std::invalid_argument("swf analysis: the time step must be positive");
    double sxw = 0;
    for (std::size_t i = 0; i < x_.size(); ++i) { sumW_ += w_[i]; sxw += w_[i] * x_[i]; }
    // Removing the weighted mean first keeps the 3x3 fit well conditioned and
    // makes dtft() blind to an offset.
    if (fitMean_) {
        offset_ = sxw / sumW_;
        for (double& v : x_) v -= offset_;
    }
}

std::complex<double> WindowedSeries::dtft(double f) const
{
    const double omega = 2.0 * std::numbers::pi * f;
    double re = 0, im = 0;
    for (std::size_t i = 0; i < x_.size(); ++i) {
        const double t = tStart_ + dt_ * static_cast<double>(i);
        const double wx = w_[i] * x_[i];
        re += wx * std::cos(omega * t);
        im -= wx * std::sin(omega * t);
    }
    return 2.0 * std::complex<double>(re, im) / sumW_;
}

namespace {

// Solves G beta = b (n x n, symmetric positive definite in exact arithmetic)
// by Gaussian elimination with partial pivoting; n is at most 2 * 8 + 1.
// Returns false for a (numerically) singular G.
bool solveSmall(std::vector<double>& G, std::vector<double>& b, std::size_t n, double scale)
{
    for (std::size_t col = 0; col < n; ++col) {
        std::size_t piv = col;
        for (std::size_t r = col + 1; r < n; ++r)
            if (std::fabs(G[r * n + col]) > std::fabs(G[piv * n + col])) piv = r;
        if (std::fabs(G[piv * n + col]) < 1e-13 * scale) return false;
        if (piv != col) {
            for (std::size_t c = 0; c < n; ++c) std::swap(G[col * n + c], G[piv * n + c]);
            std::swap(b[col], b[piv]);
        }
        for (std::size_t r = col + 1; r < n; ++r) {
            const double m = G[r * n + col] / G[col * n + col];
            for (std::size_t c = col; c < n; ++c) G[r * n + c] -= m * G[col * n + c];
            b[r] -= m * b[col];
        }
    }
    for (std::size_t r = n; r-- > 0;) {
        double s = b[r];
        for (std::size_t c = r + 1; c < n; ++c) s -= G[r * n + c] * b[c];
        b[r] = s / G[r * n + r];
    }
    return true;
}

} // namespace

// Normal equations G beta = b of the weighted least-squares fit with the basis
// {cos(n w t), sin(n w t)}_{n=1..m} [+ 1] and the window weights.
std::vector<SinusoidFit> WindowedSeries::fitHarmonics(double f, int count) const
{
    if (!(f > 0.0) || count < 1 || count > 8)
        throw std::invalid_argument("swf analysis: harmonic fit needs f > 0 and 1..8 harmonics");
    const double fNyquist = 0.5 / dt_;
    const double guard = 1.0 / duration();
    int m = 0;   // harmonics inside the resolvable band
    while (m < count && (m + 1) * f < fNyquist - guard) ++m;
    if (m == 0)
        throw std::invalid_argument("swf analysis: f = " + std::to_string(f) + " Hz is at or above the Nyquist frequency");

    const std::size_t n = 2 * static_cast<std::size_t>(m) + (fitMean_ ? 1 : 0);
    std::vector<double> G(n * n, 0.0), b(n, 0.0), phi(n);
    const double omega = 2.0 * std::numbers::pi * f;
    for (std::size_t i = 0; i < x_.size(); ++i) {
        const double t = tStart_ + dt_ * static_cast<double>(i);
        for (int h = 0; h < m; ++h) {
            phi[2 * h] = std::cos((h + 1) * omega * t);
            phi[2 * h + 1] = std::sin((h + 1) * omega * t);
        }
        if (fitMean_) phi[n - 1] = 1.0;
        const double w = w_[i];
        for (std::size_t r = 0; r < n; ++r) {
            const double wr = w * phi[r];
            b[r] += wr * x_[i];
            for (std::size_t c = r; c < n; ++c) G[r * n + c] += wr * phi[c];
        }
    }
    for (std::size_t r = 0; r < n; ++r) for (std::size_t c = 0; c < r; ++c) G[r * n + c] = G[c * n + r];

    const std::vector<double> rhs = b;
    if (!solveSmall(G, b, n, sumW_))
        throw std::invalid_argument("swf analysis: sinusoid fit is singular at f = " + std::to_string(f)
                                    + " Hz (too close to 0 or to the Nyquist frequency, or too short a record)");
    double explained = 0;
    for (std::size_t r = 0; r < n; ++r) explained += b[r] * rhs[r];

    std::vector<SinusoidFit> fits(static_cast<std::size_t>(count));
    for (int h = 0; h < count; ++h) {
        SinusoidFit& s = fits[static_cast<std::size_t>(h)];
        s.frequency = (h + 1) * f;
        s.amplitude = h < m ? std::complex<double>(b[2 * h], -b[2 * h + 1]) : std::complex<double>(0.0, 0.0);
        s.mean = fitMean_ ? offset_ + b[n - 1] : 0.0;
        s.explained = explained;
    }
    return fits;
}

SinusoidFit WindowedSeries::fit(double f) const
{
    return fitHarmonics(f, 1).front();
}

} // namespace swf
