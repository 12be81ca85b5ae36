#include "paddleTimeSeries.H"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "dictionary.H"

namespace swf {

CubicSpline::CubicSpline(std::vector<double> t, std::vector<double> y) : t_(std::move(t)), y_(std::move(y))
{
    const std::size_t n = t_.size();
    if (n < 2 || y_.size() != n) throw std::invalid_argument("swf waves: a spline needs at least 2 points, as many t as y");
    for (std::size_t i = 1; i < n; ++i)
        if (!(t_[i] > t_[i - 1])) throw std::invalid_argument("swf waves: spline times must increase strictly");
    m_.assign(n, 0.0);
    if (n < 3) return;
    // Tridiagonal system of the natural spline (m_0 = m_{n-1} = 0), by the Thomas algorithm.
    std::vector<double> c(n, 0.0), r(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i)
    {
        const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
        const double rhs = 6 * ((y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0);
        const double diag = 2 * (h0 + h1) - h0 * c[i - 1];
        c[i] = h1 / diag;
        r[i] = (rhs - h0 * r[i - 1]) / diag;
    }
    for (std::size_t i = n - 2; i >= 1; --i) m_[i] = r[i] - c[i] * m_[i + 1];
}

PaddleMotion::Sample CubicSpline::at(double t) const
{
    if (t <= t_.front()) return {y_.front(), 0, 0};
    if (t >= t_.back()) return {y_.back(), 0, 0};
    const std::size_t i = std::size_t(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
    const double h = t_[i + 1] - t_[i], A = (t_[i + 1] - t) / h, B = 1 - A;
    return {A * y_[i] + B * y_[i + 1] + ((A * A * A - A) * m_[i] + (B * B * B - B) * m_[i + 1]) * h * h / 6,
            (y_[i + 1] - y_[i]) / h - (3 * A * A - 1) / 6 * h * m_[i] + (3 * B * B - 1) / 6 * h * m_[i + 1],
            A * m_[i] + B * m_[i + 1]};
}

double meanZeroUpCrossingPeriod(const std::vector<double>& t, const std::vector<double>& y)
{
    if (y.size() < 3) return 0;
    double mean = 0;
    for (double v : y) mean += v;
    mean /= double(y.size());
    std::vector<double> crossings;
    for (std::size_t i = 1; i < y.size(); ++i)
    {
        const double a = y[i - 1] - mean, b = y[i] - mean;
        if (a < 0 && b >= 0) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
    }
    if (crossings.size() < 2) return 0;
    return (crossings.back() - crossings.front()) / double(crossings.size() - 1);
}

PaddleTimeSeries::PaddleTimeSeries(std::vector<double> t, std::vector<double> value, Quantity quantity, double depth,
                                   double g, double period, std::string source)
    : WaveModel(depth, g), spline_(t, value), quantity_(quantity), period_(period), samples_(t.size()),
      source_(std::move(source))
{
    if (!(period_ > 0)) period_ = meanZeroUpCrossingPeriod(t, value);
    if (!(period_ > 0))
        throw std::invalid_argument("swf waves: the paddle signal has fewer than two zero up-crossings: give its period");
    minValue_ = *std::min_element(value.begin(), value.end());
    maxValue_ = *std::max_element(value.begin(), value.end());
}

std::unique_ptr<WaveModel> PaddleTimeSeries::fromDictionary(const Dictionary& d, double depth, double g)
{
    namespace fs = std::filesystem;
    const fs::path given = d.get<std::string>("file");
    const fs::path caseDir = fs::path(d.fileName()).parent_path().parent_path();
    const fs::path file = given.is_absolute() ? given : caseDir / given;
    const bool angle = d.getWord("quantity", {"stroke", "angle"}) == "angle";
    const double period = d.getOrDefault<double>("period", 0.0);
    if (d.found("period") && !(period > 0)) d.error("period", "must be positive");

    std::ifstream in(file);
    if (!fs::is_regular_file(file) || !in)
        d.error("file", "cannot read the paddle signal '" + file.string() + "'");
    std::vector<double> t, v;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
    {
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream ls(line);
        double a, b;
        if (!(ls >> a)) continue;    // blank or comment line
        std::string rest;
        if (!(ls >> b) || (ls >> rest) || !std::isfinite(a) || !std::isfinite(b))
            fatalIn(file.string(), n, "expected two numbers \"t value\" per line, got '" + line + "'");
        if (!t.empty() && !(a > t.back()))
            fatalIn(file.string(), n, "the times must increase: t = " + std::to_string(a) + " after " + std::to_string(t.back()));
        t.push_back(a);
        v.push_back(angle ? b * M_PI / 180 : b);
    }
    if (t.size() < 2) d.error("file", "the paddle signal '" + file.string() + "' has fewer than two samples");
    if (angle)
        for (std::size_t i = 0; i < v.size(); ++i)
            if (!(std::abs(v[i]) < M_PI / 4))
                d.error("file", "the flap angle " + std::to_string(v[i] * 180 / M_PI) + " deg at t = " +
                                    std::to_string(t[i]) + " s is beyond 45 deg: is the file in degrees?");
    try
    {
        return std::make_unique<PaddleTimeSeries>(t, v, angle ? Quantity::angle : Quantity::stroke, depth, g, period,
                                                  file.string());
    }
    catch (const std::invalid_argument& e)
    {
        d.error(d.found("period") ? "period" : "file", std::string(e.what()).substr(11));
    }
}

double PaddleTimeSeries::eta(double, double) const
{
    throw std::logic_error("swf waves: paddleTimeSeries gives the paddle motion, not the surface elevation");
}

WaveModel::Velocity PaddleTimeSeries::velocity(double, double, double) const
{
    throw std::logic_error("swf waves: paddleTimeSeries gives the paddle motion, not the flow");
}

PaddleMotion::Sample PaddleTimeSeries::at(double t) const
{
    return spline_.at(t);
}

void PaddleTimeSeries::report(std::ostream& os) const
{
    const bool angle = quantity_ == Quantity::angle;
    const double s = angle ? 180 / M_PI : 1;
    os << "    wave model           paddleTimeSeries: " << samples_ << " samples of the " << (angle ? "angle" : "stroke")
       << " from t = " << spline_.front() << " to " << spline_.back() << " s (" << source_ << ")\n"
       << "    range                " << minValue_ * s << " .. " << maxValue_ * s << (angle ? " deg" : " m") << "\n"
       << "    period               " << period_ << " s (wavelength " << wavelength() << " m)\n";
}

} // namespace swf
