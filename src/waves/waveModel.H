#pragma once
// The wave a wavemaker is asked to make, with no particles in it: the surface elevation
// eta(x, t), the velocity (u, w)(x, z, t), the water depth, a representative period and
// celerity, and the linear components the wave is a sum of,
//
//   eta(x, t) = sum_n a_n cos(k_n x - omega_n t + phi_n),   omega_n^2 = g k_n tanh(k_n d)
//
// (x from the paddle's rest position, positive into the tank; z from the bottom, the
// still-water level at z = d, as the tank's coordinates). A wavemaker turns each
// component into a paddle motion through its transfer function H/S(k_n d)
// (wavemakerTransfer.H): the displacement a_n / (H/S)_n sin(omega_n t - phi_n) makes
// the component a_n cos(k_n x - omega_n t + phi_n) (Dean & Dalrymple 1991, ch. 6).
// A model that prescribes the paddle itself (paddleTimeSeries) has no components and
// gives the paddle motion instead.
//
// The models of constant/waveProperties are listed in waveModels.H.

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "dispersion.H"

namespace swf {

// One linear component: a cos(k x - omega t + phase).
struct WaveComponent
{
    double amplitude;   // a [m]
    double omega;       // [rad/s]
    double k;           // [rad/m], from the dispersion relation
    double phase;       // phi [rad]
};

// A paddle motion given directly (a time series), with its first two derivatives.
class PaddleMotion
{
public:
    enum class Quantity { stroke, angle };   // displacement at the still-water level [m] | flap angle [rad]
    struct Sample { double value, rate, acceleration; };
    virtual ~PaddleMotion() = default;
    virtual Quantity quantity() const = 0;
    virtual Sample at(double t) const = 0;
};

class WaveModel
{
public:
    WaveModel(double depth, double g);
    virtual ~WaveModel() = default;

    // The model's name in constant/waveProperties (regular, irregular, ...).
    virtual std::string type() const = 0;

    double depth() const { return depth_; }
    double gravity() const { return g_; }

    // Representative period (T of a regular wave, Tp of a spectrum) [s], and the
    // wavelength and phase celerity that the dispersion relation gives it.
    virtual double period() const = 0;
    virtual double wavelength() const;    // default: from period() by the dispersion relation
    double celerity() const { return wavelength() / period(); }

    // Representative height [m] (H, Hs, twice the focused crest), for the log and the checks.
    virtual double waveHeight() const = 0;

    const std::vector<WaveComponent>& components() const { return components_; }

    // Linear superposition of the components; a nonlinear model overrides them.
    virtual double eta(double x, double t) const;
    struct Velocity { double u, w; };
    virtual Velocity velocity(double x, double z, double t) const;

    // The paddle motion itself, for a model without components; nullptr otherwise.
    virtual const PaddleMotion* paddleMotion() const { return nullptr; }

    // The target spectrum S(f) [m^2/Hz] at the components' frequencies, for a model made
    // from one; empty otherwise. Written to postProcessing/ for the analysis.
    struct SpectrumLine { double f, S; };
    virtual std::vector<SpectrumLine> targetSpectrum() const { return {}; }

    // What the model is, in numbers, for the log (indented lines).
    virtual void report(std::ostream& os) const = 0;

protected:
    std::vector<WaveComponent> components_;

private:
    double depth_, g_;
};

// The target spectrum file of a model made from one (waveModel.C):
//   # comment lines (model, parameters, Hm0 of the components)
//   # f [Hz]  S_target [m^2/Hz]  amplitude [m]  phase [rad]
//   one line per component
// Written atomically; nothing is written for a model without a spectrum.
void writeTargetSpectrum(const WaveModel& model, const std::string& file);

} // namespace swf
