#pragma once
// waveBreaking: the kinematic breaking criterion during the run. A wave breaks when the
// water at its crest moves forward faster than the crest itself, u > c (Stokes 1880; the
// criterion of Perlin, Choi & Tian 2013, Annu. Rev. Fluid Mech. 45), c the phase speed.
//
//   breaking
//   {
//       type            waveBreaking;
//       sampleInterval  0.005;     // [s]; 0 (default) checks every time step
//       celerity        0.883;     // c [m/s]; default lambda/T of the wavemaker of
//                                  //     constant/waveProperties (linear dispersion relation)
//       xMin            0.1;       // [m]; default: no limit (from the wavemaker)
//       xMax            1.25;      // [m]; default: the end of the flat bottom, the largest x
//                                  //     of a fluid particle in the lowest row at the start
//       stillWaterLevel 0.25;      // [m]; default: waterDepth of constant/waveProperties
//       crestHeight     0;         // [m] above stillWaterLevel (default 0)
//   }
//
// Checked: celerity > 0; xMin and xMax must reach the water at rest, xMin < xMax;
// stillWaterLevel within the tank, crestHeight >= 0 and below the tank's top;
// sampleInterval as functionObject.H.
//
// At each sample: the largest u/c over the fluid particles near a crest, i.e. with
// xMin <= x <= xMax and z > stillWaterLevel + crestHeight (u the horizontal velocity,
// +x away from the wavemaker). xMax keeps the run-up on the beach out of the count.
// The waves broke when that largest u/c exceeds 1.
//
// Writes postProcessing/<name>/<startTime>/waveBreaking.dat: a header stating the
// definition, then "# Time  maxUByC  x" one line per sample [s - m] (NaN when no particle
// is above the level). The log gets one line the first time u > c,
//   waveBreaking: waves broke at t = 3.21 s, x = 0.74 m (u/c = 1.04)
// and one at the end of the run saying whether the waves broke.

#include <fstream>
#include <limits>

#include "functionObject.H"

namespace swf {

class WaveBreaking : public FunctionObject
{
public:
    WaveBreaking(const std::string& name, const Dictionary& dict, const RunTime& runTime, const SphSolver& solver);

    void start(const SphSolver& solver, const RunTime& runTime) override;
    void execute(const SphSolver& solver, const RunTime& runTime) override;
    void end() override;

    struct Crest
    {
        double uByC;    // largest u/c (NaN when no particle qualifies)
        double x;       // x of that particle
    };
    // The largest u/c of the fluid particles of P in xMin <= x <= xMax above zMin.
    static Crest fastestCrestParticle(const ParticleSet& P, double celerity, double xMin, double xMax, double zMin);

    double celerity() const { return celerity_; }
    double xMax() const { return xMax_; }

private:
    double sampleInterval_ = 0, nextSample_ = 0;
    double celerity_ = 0, xMin_ = 0, xMax_ = 0, zMin_ = 0;
    bool broke_ = false;
    long samples_ = 0, samplesBroken_ = 0;
    double tFirst_ = 0, xFirst_ = 0, ucFirst_ = 0;
    double ucMax_ = std::numeric_limits<double>::quiet_NaN(), tMax_ = 0, xAtMax_ = 0;
    std::ofstream out_;

    void write(const SphSolver& solver, double t);
};

} // namespace swf
