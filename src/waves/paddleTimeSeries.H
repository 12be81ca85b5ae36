#pragma once
// Paddle motion from a file, for a user who brings the signal of a flume:
//
//   waveModel
//   {
//       type      paddleTimeSeries;
//       file      "constant/paddleMotion.dat";   // relative to the case folder
//       quantity  stroke;     // stroke: paddle displacement at the still-water level [m],
//                             //         positive into the tank | angle: flap angle [deg],
//                             //         positive with the top towards the tank (flap only)
//       period    1.2;        // representative period [s] (the sound speed and time step use
//                             // its celerity; default: the mean zero-up-crossing period)
//   }
//
// The file: one sample per line, "t value", in increasing t; '#' starts a comment. The
// motion between samples is the natural cubic spline through them, so position,
// velocity and acceleration are continuous; before the first sample and after the last
// the paddle holds the end value at rest (start the signal from rest at t = 0).
// The model has no components: eta(x, t) is not known from a paddle signal.

#include <memory>
#include <string>
#include <vector>

#include "waveModel.H"

namespace swf {

class Dictionary;

// Natural cubic spline through (t_i, y_i), t strictly increasing, at least 2 points.
class CubicSpline
{
public:
    CubicSpline(std::vector<double> t, std::vector<double> y);
    PaddleMotion::Sample at(double t) const;    // value, first and second derivatives
    double front() const { return t_.front(); }
    double back() const { return t_.back(); }

private:
    std::vector<double> t_, y_, m_;    // m: second derivatives at the knots
};

class PaddleTimeSeries : public WaveModel, public PaddleMotion
{
public:
    // `samples` as (t, value); value in metres (stroke) or radians (angle).
    PaddleTimeSeries(std::vector<double> t, std::vector<double> value, Quantity quantity, double depth, double g,
                     double period = 0, std::string source = "");
    static std::unique_ptr<WaveModel> fromDictionary(const Dictionary& dict, double depth, double g);

    std::string type() const override { return "paddleTimeSeries"; }
    double period() const override { return period_; }
    double waveHeight() const override { return 0; }    // not known from the paddle
    double eta(double x, double t) const override;      // throws: not known
    Velocity velocity(double x, double z, double t) const override;
    const PaddleMotion* paddleMotion() const override { return this; }
    void report(std::ostream& os) const override;

    Quantity quantity() const override { return quantity_; }
    Sample at(double t) const override;

private:
    CubicSpline spline_;
    Quantity quantity_;
    double period_ = 0, minValue_ = 0, maxValue_ = 0;
    std::size_t samples_ = 0;
    std::string source_;
};

// Mean zero-up-crossing period of a sampled signal about its mean; 0 if it has fewer
// than two up-crossings.
double meanZeroUpCrossingPeriod(const std::vector<double>& t, const std::vector<double>& y);

} // namespace swf
