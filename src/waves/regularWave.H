#pragma once
// Regular waves: one linear component, and second-order Stokes for the comparison.
//
//   waveModel
//   {
//       type          regular;
//       waveHeight    0.025;        // H [m]
//       wavePeriod    0.4002;       // T [s]   -- or --   waveLength 0.25; (lambda [m])
//       theory        linear;       // linear (default) | secondOrderStokes
//       allowBreaking no;           // yes: accept H/lambda beyond Miche's 0.142 tanh(kd)
//   }
//
// The other of period and wavelength comes from w^2 = g k tanh(kd). The component is
// (H/2) cos(kx - wt). secondOrderStokes adds the second harmonic to eta and to the
// velocity (Dean & Dalrymple 1991, ch. 11; stokes.H):
//   eta = a cos(theta) + a2 cos(2 theta),
//   u2  = 3/4 a^2 w k cosh(2kz)/sinh^4(kd) cos(2 theta),  w2 = ... sinh(2kz) ... sin(2 theta);
// the paddle is still driven by the first-order component (a first-order wavemaker),
// so the theory changes what the wave is compared with, not the motion.
// The same keywords written in the wavemaker dictionary itself (without a waveModel
// sub-dictionary) are this model: the original layout of constant/waveProperties.

#include "waveModel.H"

namespace swf {

class Dictionary;

class RegularWave : public WaveModel
{
public:
    enum class Theory { linear, secondOrderStokes };

    // Exactly one of period and wavelength is positive; the other is derived.
    RegularWave(double waveHeight, double period, double wavelength, double depth, double g,
                Theory theory = Theory::linear);

    // From the keywords above, in `dict`; refuses a breaking wave unless allowBreaking.
    static std::unique_ptr<WaveModel> fromDictionary(const Dictionary& dict, double depth, double g);

    std::string type() const override { return "regular"; }
    double period() const override { return period_; }
    double wavelength() const override { return wavelength_; }
    double waveHeight() const override { return height_; }
    Theory theory() const { return theory_; }

    double eta(double x, double t) const override;
    Velocity velocity(double x, double z, double t) const override;
    void report(std::ostream& os) const override;

private:
    double height_, period_, wavelength_;
    Theory theory_;
};

} // namespace swf
