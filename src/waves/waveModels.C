#include "waveModels.H"

#include <cmath>
#include <cstdio>

#include "paddleTimeSeries.H"
#include "regularWave.H"
#include "spectralWaves.H"
#include "waveLimits.H"

namespace swf {

const WaveModelRegistry& waveModels()
{
    static const WaveModelRegistry registry = [] {
        WaveModelRegistry r("waveModel type");
        r.add("regular", RegularWave::fromDictionary, "one linear component (theory secondOrderStokes for eta)");
        r.add("irregular", IrregularWave::fromDictionary, "a sea from a JONSWAP or Pierson-Moskowitz spectrum");
        r.add("focused", FocusedWave::fromDictionary, "NewWave: the focused linear crest of a spectrum");
        r.add("paddleTimeSeries", PaddleTimeSeries::fromDictionary, "the paddle's stroke or angle from a file");
        return r;
    }();
    return registry;
}

std::unique_ptr<WaveModel> makeWaveModel(const Dictionary& wm, double depth, double g)
{
    if (!wm.isDict("waveModel")) return RegularWave::fromDictionary(wm, depth, g);
    const Dictionary& d = wm.subDict("waveModel");
    for (const char* keyword : {"waveHeight", "wavePeriod", "waveLength", "theory", "allowBreaking"})
        if (wm.findEntry(keyword))
            wm.error(keyword, "the wave is given by waveModel { } (line " + std::to_string(d.startLine()) +
                                  "): move this keyword there or remove it");
    auto model = waveModels().select(d, "type", "", d, depth, g);
    d.checkNoUnknownKeys();
    return model;
}

void checkBreakingLimit(const Dictionary& d, const std::string& keyword, double H, double lambda, double depth,
                        const std::string& what)
{
    if (d.getOrDefault<bool>("allowBreaking", false)) return;
    const double k = 2 * M_PI / lambda, kd = k * depth;
    const double limit = micheSteepnessLimit(kd), steepness = H / lambda;
    if (steepness <= limit) return;
    char msg[640];
    std::snprintf(msg, sizeof msg,
                  "%s = %.4g m makes H/lambda = %.4g at lambda = %.4g m, beyond the Miche breaking limit "
                  "H/lambda = 0.142 tanh(kd) = %.4g (kd = %.4g, d = %.4g m): the largest height is %.4g m. "
                  "Lower it, or write 'allowBreaking yes;' in this dictionary to generate a breaking wave",
                  what.c_str(), H, steepness, lambda, limit, kd, depth, limit * lambda);
    d.error(keyword, msg);
}

} // namespace swf
