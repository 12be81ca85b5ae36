#pragma once
// The wave models of constant/waveProperties, chosen by `type` in the wavemaker's
// `waveModel` sub-dictionary (one add() line each in waveModels.C):
//
//   regular            one linear component; theory secondOrderStokes for eta (regularWave.H)
//   irregular          a sea from a JONSWAP or Pierson-Moskowitz spectrum (spectralWaves.H)
//   focused            NewWave: the linear focused crest of a spectrum (spectralWaves.H)
//   paddleTimeSeries   the paddle's stroke or angle from a file (paddleTimeSeries.H)
//
//   wavemaker
//   {
//       type        flap;              // the paddle (flapWavemaker.H, pistonWavemaker.H)
//       body        flap;
//       waterDepth  0.5;
//       waveModel   { type irregular; spectrum JONSWAP; Hs 0.05; Tp 1.2; ... }
//       ramp        { type tanh; duration 2; }
//   }
//
// Without a waveModel sub-dictionary the wavemaker's own waveHeight and wavePeriod (or
// waveLength), with the optional theory and allowBreaking, are the regular model: the
// original layout keeps working unchanged.

#include <memory>
#include <string>

#include "registry.H"
#include "waveModel.H"

namespace swf {

// name -> factory(the model's dictionary, water depth d [m], g [m/s^2]).
using WaveModelRegistry = Registry<std::unique_ptr<WaveModel>(const Dictionary&, double, double)>;
const WaveModelRegistry& waveModels();

// The wave model of a wavemaker dictionary (see above).
std::unique_ptr<WaveModel> makeWaveModel(const Dictionary& wavemaker, double depth, double g);

// Refuses a wave steeper than Miche's limit H/lambda = 0.142 tanh(kd) (waveLimits.H)
// unless `dict` says `allowBreaking yes;`: a FatalError at `keyword`'s line giving the
// steepness, the limit and the largest height. `what` names H in the message.
void checkBreakingLimit(const Dictionary& dict, const std::string& keyword, double waveHeight, double wavelength,
                        double depth, const std::string& what);

} // namespace swf
