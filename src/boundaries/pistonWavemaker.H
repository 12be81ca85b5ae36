#pragma once
// Piston wavemaker, constant/waveProperties: a vertical paddle moving as a whole along x.
//
//   wavemaker
//   {
//       type        piston;
//       body        piston;        // the moving body of system/blockParticlesDict
//       waterDepth  0.5;           // d [m]; the still-water level is z = d
//       waveHeight  0.04;          // H [m]   } the regular wave, or a waveModel { }
//       wavePeriod  1.0;           // T [s]   } sub-dictionary (waveModels.H)
//       ramp        { type tanh; duration 2; }
//   }
//
// Each component a_n (k_n, w_n, phi_n) of the model gets the stroke S_n = 2 a_n / (H/S)_n
// from the piston's transfer function (Biesel & Suquet 1951; Dean & Dalrymple 1991, ch. 6)
//   H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd)      (-> 2 in deep water, kd in shallow)
// and the paddle's displacement is
//   X(t) = R(t) sum_n S_n/2 sin(w_n t - phi_n),    x = x0 + X, z = z0,
// with R the ramp (wavemaker.H). A paddleTimeSeries gives X(t) itself (quantity stroke).

#include "wavemaker.H"

namespace swf {

class PistonWavemaker : public Wavemaker
{
public:
    PistonWavemaker(const ParticleSet& particles, const Dictionary& dict, double g);

    Kinematics kinematics(double x0, double z0, double t) const override;
    void report(std::ostream& os) const override;

    double displacement(double t) const { return signal(t).q; }    // X(t) [m]
    // Half stroke S/2 of a regular wave, sum_n S_n/2 of a spectrum [m].
    double strokeAmplitude() const { return amplitude_; }

private:
    double amplitude_ = 0, transfer_ = 0;
};

} // namespace swf
