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
// The other of period and wavelength comes from the finite-depth dispersion relation
// w^2 = g k tanh(kd). The stroke S = H / (H/S) from the hinged-flap transfer function
// (physics.md eq. 20), theta0 = atan(s/(d - l)), l the hinge height. The flap turns
// rigidly about the hinge (physics.md eq. 21):
//   theta(t) = theta0 R(t) sin(w t)
// with R the ramp: tanh: R = tanh(3 t / (duration T)) (0.995 at the end of the ramp;
// the paper's tanh(w t) is duration = 3/(2 pi) = 0.477 periods); cosine:
// R = (1 - cos(pi t / (duration T)))/2 until the end, then 1; none: R = 1.
// Particles carry the exact velocity and acceleration of that rotation.

#include "bodyMotion.H"
#include "wavemakerTransfer.H"

namespace swf {

class FlapWavemaker : public BodyMotion
{
public:
    FlapWavemaker(const ParticleSet& particles, const Dictionary& dict, double g);

    Kinematics kinematics(double x0, double z0, double t) const override;
    void report(std::ostream& os) const override;
    double waveCelerity() const override { return wavelength_ / period_; }

    double angle(double t) const;            // theta(t) [rad]
    double theta0() const { return theta0_; }
    double period() const { return period_; }
    double wavelength() const { return wavelength_; }
    double waterDepth() const { return depth_; }
    double waveHeight() const { return height_; }

private:
    enum class Ramp { tanh, cosine, none };
    double hingeX_ = 0, hingeZ_ = 0, depth_ = 0, height_ = 0, period_ = 0, wavelength_ = 0;
    double omega_ = 0, theta0_ = 0, rampDuration_ = 0, transfer_ = 0, stroke_ = 0;
    StrokeConvention convention_ = StrokeConvention::linearTheory;
    Ramp ramp_ = Ramp::tanh;

    // R, dR/dt, d2R/dt2.
    void rampValue(double t, double& R, double& dR, double& d2R) const;
};

} // namespace swf
