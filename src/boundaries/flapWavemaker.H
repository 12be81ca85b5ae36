#pragma once
// Flap wavemaker, constant/waveProperties:
//
//   wavemaker
//   {
//       type             flap;
//       body             flap;          // the moving body of system/blockParticlesDict
//       hinge            (0 0 0);       // hinge point (x y z) [m]; the tank bottom is z = 0
//       waterDepth       0.25;          // d [m]; the still-water level is z = d
//       waveHeight       0.025;         // H [m], the target height
//       wavePeriod       0.4002;        // T [s]   -- or --   waveLength 0.25; (lambda [m])
//       strokeConvention linearTheory;  // linearTheory (s = S/2) | paper (s = S)
//       ramp             { type tanh; duration 0.477; }   // tanh | cosine | none; in periods
//   }
//
// or, for any wave model of waveModels.H (irregular, focused, paddleTimeSeries, regular),
// a waveModel sub-dictionary instead of waveHeight and wavePeriod:
//
//   wavemaker
//   {
//       type flap;  body flap;  hinge (0 0 0);  waterDepth 0.5;
//       waveModel { type irregular; spectrum JONSWAP; Hs 0.05; Tp 1.2; gamma 3.3; duration 60; }
//   }
//
// Each component a_n (k_n, w_n, phi_n) of the model gets the stroke S_n = 2 a_n / (H/S)_n
// from the hinged-flap transfer function (physics.md eq. 20, hinge height l), the
// excursion s_n = S_n/2 (or S_n, strokeConvention paper) at the still-water level and
// the angle theta_n = atan(s_n / (d - l)). The flap turns rigidly about the hinge
// (physics.md eq. 21) by the superposition of the components (linear theory)
//   theta(t) = R(t) sum_n theta_n sin(w_n t - phi_n)
// with R the ramp (wavemaker.H). A regular wave is one component: theta0 R sin(w t).
// A paddleTimeSeries gives theta(t) itself (quantity angle) or the excursion X(t) at the
// still-water level (quantity stroke, theta = atan(X / (d - l))).
// Particles carry the exact velocity and acceleration of that rotation.

#include "wavemaker.H"
#include "wavemakerTransfer.H"

namespace swf {

class FlapWavemaker : public Wavemaker
{
public:
    FlapWavemaker(const ParticleSet& particles, const Dictionary& dict, double g);

    Kinematics kinematics(double x0, double z0, double t) const override;
    void report(std::ostream& os) const override;

    double angle(double t) const;            // theta(t) [rad]
    // Angle amplitude [rad]: theta0 of a regular wave, sum_n |theta_n| (the largest angle
    // the components can reach together) of a spectrum.
    double theta0() const { return theta0_; }

private:
    double hingeX_ = 0, hingeZ_ = 0, theta0_ = 0, transfer_ = 0, stroke_ = 0;
    StrokeConvention convention_ = StrokeConvention::linearTheory;

    struct Angle { double theta, rate, acceleration; };
    Angle angleOf(double t) const;
};

} // namespace swf
