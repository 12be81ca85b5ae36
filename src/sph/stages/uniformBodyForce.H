#pragma once
// A uniform body force per unit mass added to the fluid's acceleration, a stage of
// constant/sphModels (stage.H) at the afterForces hook:
//
//   drivingForce
//   {
//       type        uniformBodyForce;
//       value       (0.1 0 0);       // [m/s^2], x y z (y must be 0: the tank is x-z)
//   }
//
// For a flow driven by a pressure gradient (a periodic channel) or a tilted tank
// without tilting it.

#include <array>
#include <string>

#include "particleSet.H"
#include "sphFields.H"
#include "stage.H"

namespace swf {

class UniformBodyForce : public Stage
{
public:
    UniformBodyForce(const std::string& name, const Dictionary& dict) : name_(name)
    {
        const auto v = dict.get<std::array<double, 3>>("value");
        if (v[1] != 0) dict.error("value", "the tank is 2-D in the x-z plane: the y component must be 0");
        ax_ = v[0];
        az_ = v[2];
        dict.checkNoUnknownKeys();
    }
    const std::string& name() const override { return name_; }
    StageHook hook() const override { return StageHook::afterForces; }
    void run(StepContext& step) override
    {
        const ParticleSet& P = step.particles;
        SphFields& f = step.fields;
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.type[i] == std::uint8_t(ParticleType::fluid))
            {
                f.ax[i] += ax_;
                f.az[i] += az_;
            }
    }
    std::string describe() const override
    {
        return name_ + ": uniformBodyForce (" + std::to_string(ax_) + " 0 " + std::to_string(az_) + ") m/s^2";
    }

private:
    std::string name_;
    double ax_ = 0, az_ = 0;
};

} // namespace swf
