#include "spectralWaves.H"

#include <cmath>
#include <ostream>
#include <stdexcept>

#include "dictionary.H"
#include "waveModels.H"

namespace swf {

namespace {

ComponentGrid gridOf(const SpectralGrid& g)
{
    int N = g.components;
    if (N <= 0) N = int(std::floor((g.fMax - g.fMin) * g.duration + 1e-9));
    return componentFrequencies(g.fMin, g.fMax, N, g.duration);
}

WaveComponent component(double a, double f, double phase, double depth, double g)
{
    const double omega = 2 * M_PI * f;
    return {a, omega, waveNumber(omega, depth, g), phase};
}

// The spectrum's keywords; Hs only where the model needs it (1 otherwise: a shape).
WaveSpectrum readSpectrum(const Dictionary& d, bool needHs)
{
    const bool jonswap = d.getWord("spectrum", {"JONSWAP", "PiersonMoskowitz"}) == "JONSWAP";
    double Hs = 1;
    if (needHs)
    {
        Hs = d.get<double>("Hs");
        if (!(Hs > 0)) d.error("Hs", "must be positive");
    }
    const double Tp = d.get<double>("Tp");
    if (!(Tp > 0)) d.error("Tp", "must be positive");
    if (!jonswap) return WaveSpectrum(WaveSpectrum::Shape::PiersonMoskowitz, Hs, Tp);
    const double gamma = d.getOrDefault<double>("gamma", 3.3);
    const double sigmaA = d.getOrDefault<double>("sigmaA", 0.07), sigmaB = d.getOrDefault<double>("sigmaB", 0.09);
    if (!(gamma >= 1 && gamma <= 20)) d.error("gamma", "must be between 1 (Pierson-Moskowitz) and 20");
    if (!(sigmaA > 0 && sigmaA < 1)) d.error("sigmaA", "must be between 0 and 1");
    if (!(sigmaB > 0 && sigmaB < 1)) d.error("sigmaB", "must be between 0 and 1");
    return WaveSpectrum(WaveSpectrum::Shape::JONSWAP, Hs, Tp, gamma, sigmaA, sigmaB);
}

SpectralGrid readGrid(const Dictionary& d, double fp)
{
    SpectralGrid g;
    const auto band = d.getOrDefault<std::array<double, 2>>("frequencyBand", {0.5, 2.5});
    if (!(band[0] > 0 && band[1] > band[0])) d.error("frequencyBand", "needs 0 < fMin < fMax (in units of fp)");
    g.fMin = band[0] * fp;
    g.fMax = band[1] * fp;
    g.duration = d.get<double>("duration");
    if (!(g.duration > 0)) d.error("duration", "must be positive (at least the run's endTime)");
    g.components = d.getOrDefault<int>("components", 0);
    if (d.found("components") && g.components < 1) d.error("components", "must be at least 1");
    try
    {
        const ComponentGrid cg = gridOf(g);
        if (cg.f.empty()) d.error("duration", "leaves no component in the band: make it longer");
    }
    catch (const std::invalid_argument& e)
    {
        d.error(d.found("components") ? "components" : "duration", std::string(e.what()).substr(11));
    }
    return g;
}

void reportSpectrum(std::ostream& os, const WaveSpectrum& s)
{
    os << "    spectrum             " << s.name();
    if (s.shape() == WaveSpectrum::Shape::JONSWAP) os << " (gamma = " << s.gamma() << ", C(gamma) = " << s.normalisation() << ")";
    os << ", Tp = " << s.Tp() << " s (fp = " << s.peakFrequency() << " Hz)\n";
}

void reportComponents(std::ostream& os, const std::vector<WaveComponent>& c, double df, double duration, double depth)
{
    const double f0 = c.front().omega / (2 * M_PI), f1 = c.back().omega / (2 * M_PI);
    os << "    components           " << c.size() << ", f = " << f0 << " .. " << f1 << " Hz, df = " << df
       << " Hz (repeats after " << 1 / df << " s; duration " << duration << " s)\n"
       << "    kd                   " << c.front().k * depth << " .. " << c.back().k * depth << "\n";
}

} // namespace

// ---- irregular ---------------------------------------------------------------------

IrregularWave::IrregularWave(const WaveSpectrum& spectrum, const SpectralGrid& grid, double depth, double g,
                             std::uint64_t seed, Amplitudes amplitudes)
    : WaveModel(depth, g), spectrum_(spectrum), duration_(grid.duration), seed_(seed), amplitudes_(amplitudes)
{
    const ComponentGrid cg = gridOf(grid);
    df_ = cg.df;
    UniformSequence u(seed);
    for (double f : cg.f)
    {
        const double phase = 2 * M_PI * u.next();
        double a2 = 2 * spectrum_(f) * df_;
        if (amplitudes_ == Amplitudes::random) a2 *= -std::log1p(-u.next());
        components_.push_back(component(std::sqrt(a2), f, phase, depth, g));
    }
}

std::unique_ptr<WaveModel> IrregularWave::fromDictionary(const Dictionary& d, double depth, double g)
{
    const WaveSpectrum s = readSpectrum(d, true);
    const SpectralGrid grid = readGrid(d, s.peakFrequency());
    const long seed = d.getOrDefault<long>("seed", 1);
    if (seed < 0) d.error("seed", "must not be negative");
    const auto amps = d.getWordOrDefault("amplitudes", {"deterministic", "random"}, "deterministic") == "random"
                          ? Amplitudes::random
                          : Amplitudes::deterministic;
    auto wave = std::make_unique<IrregularWave>(s, grid, depth, g, std::uint64_t(seed), amps);
    checkBreakingLimit(d, "Hs", s.Hs(), wave->wavelength(), depth, "the significant height Hs (at the peak period)");
    return wave;
}

std::vector<WaveModel::SpectrumLine> IrregularWave::targetSpectrum() const
{
    std::vector<SpectrumLine> lines;
    for (const auto& c : components_)
    {
        const double f = c.omega / (2 * M_PI);
        lines.push_back({f, spectrum_(f)});
    }
    return lines;
}

void IrregularWave::report(std::ostream& os) const
{
    double m0 = 0;
    for (const auto& c : components_) m0 += 0.5 * c.amplitude * c.amplitude;
    os << "    wave model           irregular, Hs = " << spectrum_.Hs() << " m (components: Hm0 = " << 4 * std::sqrt(m0)
       << " m), seed " << seed_ << ", " << (amplitudes_ == Amplitudes::random ? "random" : "deterministic")
       << " amplitudes\n";
    reportSpectrum(os, spectrum_);
    reportComponents(os, components_, df_, duration_, depth());
    os << "    peak wavelength      " << wavelength() << " m\n";
}

// ---- focused -----------------------------------------------------------------------

FocusedWave::FocusedWave(const WaveSpectrum& shape, const SpectralGrid& grid, double depth, double g, double A,
                         double xf, double tf)
    : WaveModel(depth, g), spectrum_(shape), duration_(grid.duration), crest_(A), xf_(xf), tf_(tf)
{
    if (!(A > 0)) throw std::invalid_argument("swf waves: the crest amplitude must be positive");
    const ComponentGrid cg = gridOf(grid);
    df_ = cg.df;
    double sum = 0;
    for (double f : cg.f) sum += spectrum_(f);
    for (double f : cg.f)
    {
        WaveComponent c = component(A * spectrum_(f) / sum, f, 0, depth, g);
        c.phase = c.omega * tf - c.k * xf;
        components_.push_back(c);
    }
}

std::unique_ptr<WaveModel> FocusedWave::fromDictionary(const Dictionary& d, double depth, double g)
{
    const WaveSpectrum s = readSpectrum(d, false);
    const SpectralGrid grid = readGrid(d, s.peakFrequency());
    const double A = d.get<double>("crestAmplitude");
    if (!(A > 0)) d.error("crestAmplitude", "must be positive");
    const double xf = d.get<double>("focusPosition");
    if (!(xf >= 0)) d.error("focusPosition", "must be in the tank (x >= 0 from the paddle)");
    const double tf = d.get<double>("focusTime");
    if (!(tf > 0)) d.error("focusTime", "must be positive");
    if (!(tf < grid.duration)) d.error("focusTime", "must come before the end of the duration (" + std::to_string(grid.duration) + " s)");
    auto wave = std::make_unique<FocusedWave>(s, grid, depth, g, A, xf, tf);
    checkBreakingLimit(d, "crestAmplitude", 2 * A, wave->wavelength(), depth, "twice the crest amplitude, 2A (at the peak period)");
    return wave;
}

std::vector<WaveModel::SpectrumLine> FocusedWave::targetSpectrum() const
{
    std::vector<SpectrumLine> lines;
    for (const auto& c : components_) lines.push_back({c.omega / (2 * M_PI), c.amplitude * c.amplitude / (2 * df_)});
    return lines;
}

void FocusedWave::report(std::ostream& os) const
{
    os << "    wave model           focused (NewWave), crest A = " << crest_ << " m at x = " << xf_ << " m, t = " << tf_
       << " s\n";
    reportSpectrum(os, spectrum_);
    reportComponents(os, components_, df_, duration_, depth());
    os << "    eta at the paddle    " << eta(0, 0) << " m at t = 0 (" << 100 * std::abs(eta(0, 0)) / crest_
       << " % of A)\n"
       << "    peak wavelength      " << wavelength() << " m\n";
}

} // namespace swf
