#include "flapWavemaker.H"

#include <cmath>
#include <iomanip>
#include <ostream>

#include "dispersion.H"

namespace swf {

FlapWavemaker::FlapWavemaker(const ParticleSet& particles, const Dictionary& d, double g)
    : BodyMotion(particles, d.get<std::string>("body"), d)
{
    const auto hinge = d.getOrDefault<std::array<double, 3>>("hinge", {0, 0, 0});
    hingeX_ = hinge[0];
    hingeZ_ = hinge[2];
    depth_ = d.get<double>("waterDepth");
    height_ = d.get<double>("waveHeight");
    if (!(depth_ > 0)) d.error("waterDepth", "must be positive");
    if (!(height_ > 0)) d.error("waveHeight", "must be positive");
    if (!(hingeZ_ >= 0 && hingeZ_ < depth_)) d.error("hinge", "the hinge must lie between the bottom (z = 0) and the still-water level");

    const bool hasPeriod = d.found("wavePeriod"), hasLength = d.found("waveLength");
    if (hasPeriod == hasLength)
        d.error(hasPeriod ? "waveLength" : "wavePeriod", "give exactly one of wavePeriod and waveLength");
    if (hasPeriod)
    {
        period_ = d.get<double>("wavePeriod");
        if (!(period_ > 0)) d.error("wavePeriod", "must be positive");
        wavelength_ = wavelengthFromPeriod(period_, depth_, g);
    }
    else
    {
        wavelength_ = d.get<double>("waveLength");
        if (!(wavelength_ > 0)) d.error("waveLength", "must be positive");
        period_ = periodFromWavelength(wavelength_, depth_, g);
    }
    omega_ = 2 * M_PI / period_;

    convention_ = d.getWordOrDefault("strokeConvention", {"linearTheory", "paper"}, "linearTheory") == "paper"
                      ? StrokeConvention::paper
                      : StrokeConvention::linearTheory;
    const double k = 2 * M_PI / wavelength_;
    const FlapAmplitude a = flapAmplitude(height_, k, depth_, hingeZ_, convention_);
    theta0_ = a.theta0;
    transfer_ = a.transfer;
    stroke_ = a.stroke;

    const Dictionary& rampDict = d.subDictOrEmpty("ramp");
    const std::string rampType = rampDict.getWordOrDefault("type", {"tanh", "cosine", "none"}, "tanh");
    ramp_ = rampType == "tanh" ? Ramp::tanh : rampType == "cosine" ? Ramp::cosine : Ramp::none;
    rampDuration_ = rampDict.getOrDefault<double>("duration", 2.0) * period_;
    if (ramp_ != Ramp::none && !(rampDuration_ > 0)) rampDict.error("duration", "must be positive (in wave periods)");
    rampDict.checkNoUnknownKeys();
    d.checkKeys({"type"});
}

void FlapWavemaker::rampValue(double t, double& R, double& dR, double& d2R) const
{
    R = 1; dR = 0; d2R = 0;    // no ramp, and the end of a finite one
    switch (ramp_)
    {
        case Ramp::none: return;
        case Ramp::tanh:
        {
            const double a = 3.0 / rampDuration_, th = std::tanh(a * t), s2 = 1 - th * th;
            R = th; dR = a * s2; d2R = -2 * a * a * th * s2;
            return;
        }
        case Ramp::cosine:
        {
            if (t >= rampDuration_) return;
            const double a = M_PI / rampDuration_;
            R = 0.5 * (1 - std::cos(a * t)); dR = 0.5 * a * std::sin(a * t); d2R = 0.5 * a * a * std::cos(a * t);
            return;
        }
    }
}

double FlapWavemaker::angle(double t) const
{
    double R, dR, d2R;
    rampValue(t, R, dR, d2R);
    return theta0_ * R * std::sin(omega_ * t);
}

BodyMotion::Kinematics FlapWavemaker::kinematics(double x0, double z0, double t) const
{
    double R, dR, d2R;
    rampValue(t, R, dR, d2R);
    const double s = std::sin(omega_ * t), c = std::cos(omega_ * t);
    const double theta = theta0_ * R * s;
    const double thetaDot = theta0_ * (dR * s + R * omega_ * c);
    const double thetaDDot = theta0_ * (d2R * s + 2 * dR * omega_ * c - R * omega_ * omega_ * s);

    // Rotation about the hinge; positive theta tips the top of the flap towards +x.
    const double rx = x0 - hingeX_, rz = z0 - hingeZ_;
    const double ct = std::cos(theta), st = std::sin(theta);
    const double px = rx * ct + rz * st, pz = -rx * st + rz * ct;    // relative position now
    // v = thetaDot * (pz, -px);  a = thetaDDot * (pz, -px) - thetaDot^2 * (px, pz)
    return {hingeX_ + px, hingeZ_ + pz,
            thetaDot * pz, -thetaDot * px,
            thetaDDot * pz - thetaDot * thetaDot * px, -thetaDDot * px - thetaDot * thetaDot * pz};
}

void FlapWavemaker::report(std::ostream& os) const
{
    const double k = 2 * M_PI / wavelength_;
    os << "Flap wavemaker on body '" << bodyName() << "'\n"
       << "    wave height H        " << height_ << " m\n"
       << "    period T             " << period_ << " s (f = " << 1 / period_ << " Hz)\n"
       << "    wavelength           " << wavelength_ << " m (finite-depth dispersion, kd = " << k * depth_ << ")\n"
       << "    water depth d        " << depth_ << " m, hinge at (" << hingeX_ << ", " << hingeZ_ << ")\n"
       << "    transfer H/S         " << transfer_ << ", stroke S = " << stroke_ << " m ("
       << (convention_ == StrokeConvention::paper ? "paper: s = S" : "linear theory: s = S/2") << ")\n"
       << "    flap angle theta0    " << theta0_ * 180 / M_PI << " deg\n"
       << "    ramp                 "
       << (ramp_ == Ramp::none ? std::string("none")
                               : std::string(ramp_ == Ramp::tanh ? "tanh" : "cosine") + " over " +
                                     std::to_string(rampDuration_ / period_) + " periods")
       << "\n";
}

} // namespace swf
