#pragma once
// What every paddle shares: the wave model it makes (waveModels.H), the water depth, the
// smooth start, and its motion q(t) (the flap's angle, the piston's stroke) as the sum
// of the model's components, each through the paddle's transfer function:
//
//   q(t) = R(t) sum_n q_n sin(w_n t - phi_n)
//
// (q_n = a_n / (H/S)_n for a piston's displacement: the component a_n cos(k_n x - w_n t + phi_n)
// leads the paddle's displacement by a quarter period, Dean & Dalrymple 1991, ch. 6), or,
// for a paddleTimeSeries model, q(t) = R(t) times the file's signal.
//
//   wavemaker
//   {
//       type        flap;                 // flap | piston
//       body        flap;                 // the moving body of system/blockParticlesDict
//       waterDepth  0.25;                 // d [m]; the still-water level is z = d
//       waveModel   { type regular; waveHeight 0.025; waveLength 0.25; }
//                                         // or waveHeight/wavePeriod here (waveModels.H)
//       ramp        { type tanh; duration 2; }   // tanh | cosine | none; duration in periods
//   }
//
// Ramp R(t): tanh: R = tanh(3 t / (duration T)) (0.995 at the end of the ramp; the
// paper's tanh(w t) is duration = 3/(2 pi) = 0.477 periods); cosine:
// R = (1 - cos(pi t / (duration T)))/2 until the end, then 1; none: R = 1. T is the
// model's period (Tp of a spectrum). Default: tanh over 2 periods; none for a
// paddleTimeSeries (the file's signal is used as it is).
//
// Active absorption (activeAbsorption.H): an `absorption { type narrowBand; ... }`
// sub-dictionary adds the correction X_c(t) of the paddle's excursion at the still-water
// level to q (converted to the paddle's q: an angle X_c/(d - l) for the flap), which the
// stage paddleAbsorption (src/sph/stages/paddleAbsorption.H) updates from the elevation
// measured at the paddle's face. Default none: q is the wave model's alone.

#include <complex>
#include <memory>
#include <vector>

#include "activeAbsorption.H"
#include "bodyMotion.H"
#include "waveModel.H"

namespace swf {

class Wavemaker : public BodyMotion
{
public:
    const WaveModel& waveModel() const { return *model_; }
    double waterDepth() const { return depth_; }
    double period() const { return model_->period(); }
    double wavelength() const { return model_->wavelength(); }
    double waveHeight() const { return model_->waveHeight(); }
    double waveCelerity() const override { return model_->celerity(); }
    double wavePeriod() const override { return model_->period(); }

    // One line of the paddle's motion: amplitude sin(omega t - phase).
    struct Line { double amplitude, omega, phase; };
    const std::vector<Line>& lines() const { return lines_; }

    // q, dq/dt, d2q/dt2 at t, ramp included: the sum of the lines, or the time series,
    // plus the absorber's correction.
    struct Signal { double q, dq, d2q; };
    Signal signal(double t) const;

    // -- Active absorption ---------------------------------------------------------
    // The absorber of the `absorption` sub-dictionary; nullptr for none (the default).
    PaddleAbsorber* absorber() { return absorber_.get(); }
    const PaddleAbsorber* absorber() const { return absorber_.get(); }
    const PaddleGeometry& geometry() const { return geometry_; }
    // The linear elevation [m] that the paddle's motion makes at a gauge, ramp included:
    //   R(t) sum_n Re[a_n r_n e^{i(phi_n - w_n t)}],
    // r_n the gauge's response to component n (e^{i k_n x} for the progressive wave at a
    // point x from the face; evanescent modes add i beta e^{-kappa x}); the target the
    // measured elevation is compared with (twice that for the flap's paper convention).
    double targetElevation(double t, const std::vector<std::complex<double>>& response) const;
    // The progressive wave alone at distance x [m] from the face.
    double targetElevation(double x, double t) const;
    // x of the paddle's face at the still-water level at t, for the body point that starts
    // at (x0, waterDepth) on the face.
    virtual double faceAtStillWaterLevel(double x0, double t) const;

protected:
    Wavemaker(const ParticleSet& particles, const Dictionary& dict, double g);
    // The derived paddle sets its lines from the model's components, after its own keywords.
    void setLines(std::vector<Line> lines) { lines_ = std::move(lines); }
    void reportCommon(std::ostream& os) const;    // the wave model and the ramp
    const PaddleMotion* timeSeries() const { return model_->paddleMotion(); }
    // Reads the `absorption` sub-dictionary (before the derived paddle checks its keys):
    // the paddle's geometry for the gain and the evanescent modes, how many units
    // of q one metre of excursion at the still-water level is, and the ratio of the
    // generated wave to the model's (2 for the flap's paper convention).
    void readAbsorption(const Dictionary& dict, const PaddleGeometry& geometry, double signalPerExcursion,
                        double generatedScale = 1);

private:
    enum class Ramp { tanh, cosine, none };
    std::unique_ptr<WaveModel> model_;
    std::vector<Line> lines_;
    std::unique_ptr<PaddleAbsorber> absorber_;
    PaddleGeometry geometry_;
    double signalPerExcursion_ = 1, generatedScale_ = 1;
    double depth_ = 0, rampDuration_ = 0;
    Ramp ramp_ = Ramp::tanh;

    // R, dR/dt, d2R/dt2.
    void rampValue(double t, double& R, double& dR, double& d2R) const;
};

} // namespace swf
