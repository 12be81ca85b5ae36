#include "waveTank.H"

#include <cmath>

#include "dictionary.H"
#include "dispersion.H"

namespace swf {

void readDensityAndGravity(const std::filesystem::path& caseDir, double& rho, double& g)
{
    const Dictionary transport = Dictionary::readRequired(caseDir / "constant" / "transportProperties", "rho0");
    rho = transport.get<double>("rho0");
    if (!(rho > 0)) transport.error("rho0", "must be positive");

    const Dictionary gd = Dictionary::readRequired(caseDir / "constant" / "g", "gravity");
    const auto gv = gd.get<std::array<double, 3>>("value");
    g = std::sqrt(gv[0] * gv[0] + gv[1] * gv[1] + gv[2] * gv[2]);
    if (!(g > 0)) gd.error("value", "gravity must not be zero");
}

WaveTank readWaveTank(const std::filesystem::path& caseDir)
{
    WaveTank w;
    readDensityAndGravity(caseDir, w.rho, w.g);

    const Dictionary wp = Dictionary::readRequired(caseDir / "constant" / "waveProperties", "the wavemaker: depth, height, period");
    if (!wp.isDict("wavemaker")) fatal((caseDir / "constant" / "waveProperties").string() + ": no wavemaker { } dictionary");
    const Dictionary& d = wp.subDict("wavemaker");
    w.depth = d.get<double>("waterDepth");
    w.waveHeight = d.get<double>("waveHeight");
    if (!(w.depth > 0)) d.error("waterDepth", "must be positive");
    if (!(w.waveHeight > 0)) d.error("waveHeight", "must be positive");
    const auto hinge = d.getOrDefault<std::array<double, 3>>("hinge", {0, 0, 0});
    w.hingeHeight = hinge[2];
    if (!(w.hingeHeight >= 0 && w.hingeHeight < w.depth))
        d.error("hinge", "the hinge must lie between the bottom (z = 0) and the still-water level");

    const bool hasPeriod = d.found("wavePeriod"), hasLength = d.found("waveLength");
    if (hasPeriod == hasLength) d.error(hasPeriod ? "waveLength" : "wavePeriod", "give exactly one of wavePeriod and waveLength");
    if (hasPeriod)
    {
        w.period = d.get<double>("wavePeriod");
        if (!(w.period > 0)) d.error("wavePeriod", "must be positive");
        w.wavelength = wavelengthFromPeriod(w.period, w.depth, w.g);
    }
    else
    {
        w.wavelength = d.get<double>("waveLength");
        if (!(w.wavelength > 0)) d.error("waveLength", "must be positive");
        w.period = periodFromWavelength(w.wavelength, w.depth, w.g);
    }
    w.k = 2 * M_PI / w.wavelength;
    w.frequency = 1 / w.period;
    w.groupCelerity = groupCelerity(w.k, w.depth, w.g);

    w.convention = d.getWordOrDefault("strokeConvention", {"linearTheory", "paper"}, "linearTheory") == "paper"
                       ? StrokeConvention::paper
                       : StrokeConvention::linearTheory;
    // Same defaults as flapWavemaker.C: tanh over 2 periods.
    const Dictionary& ramp = d.subDictOrEmpty("ramp");
    w.rampType = ramp.getWordOrDefault("type", {"tanh", "cosine", "none"}, "tanh");
    w.rampDuration = w.rampType == "none" ? 0.0 : ramp.getOrDefault<double>("duration", 2.0) * w.period;
    if (!(w.rampDuration >= 0)) ramp.error("duration", "must not be negative (in wave periods)");
    w.paddle = d.getWordOrDefault("type", {"flap", "piston"}, "flap");
    if (w.paddle == "piston")
    {
        w.pistonTransfer = pistonTransferFunction(w.k * w.depth);
        w.pistonStroke = w.waveHeight / w.pistonTransfer;
    }
    else w.flap = flapAmplitude(w.waveHeight, w.k, w.depth, w.hingeHeight, w.convention);
    return w;
}

} // namespace swf
