#pragma once
// Damping zone: a stage after the corrector that relaxes the fluid's velocity towards
// zero over a length of the tank, an alternative to the beach (Altomare et al. 2017,
// "Long-crested wave generation and absorption for SPH-based DualSPHysics model",
// Coastal Engineering 127):
//
//   v <- v f(x, dt),   f = 1 - dt beta s^4,   s = (x - start) / (end - start) clipped to [0, 1]
//
// so f = 1 at `start` (no jump in the damping where the zone begins), the full rate beta
// at `end` and beyond; f is kept >= 0. `end` < `start` damps towards -x (a zone at the
// left end). Fluid particles only; walls and bodies keep their prescribed velocities.
// The default rate 40 1/s comes from a sweep on tutorials/absorbingTank (2-wavelength zone,
// kd = 3.27, docs/absorption.md): K_r = 6.3, 5.4, 4.4, 4.0, 4.0 % at beta = 5, 10, 20, 40,
// 80 1/s. Below 20 the wave that reaches the end wall comes back; above 40 nothing is gained.
//
//   constant/sphModels
//   dampingZone
//   {
//       type    dampingZone;
//       start   2.5;       // x [m] where the zone begins (f = 1)
//       end     3.5;       // x [m] of the full damping rate (two wavelengths from start, say)
//       beta    40;        // full damping rate [1/s] (default 40; DualSPHysics' redumax is 10)
//   }

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "dictionary.H"
#include "particleSet.H"
#include "stage.H"

namespace swf {

struct DampingZoneParameters
{
    double start = 0, end = 1, beta = 40;

    // The factor f(x, dt) of the equation above.
    double factor(double x, double dt) const
    {
        double s = (x - start) / (end - start);
        if (!(s > 0)) return 1;
        if (s > 1) s = 1;
        const double s2 = s * s;
        return std::max(0.0, 1 - dt * beta * s2 * s2);
    }

    void apply(ParticleSet& P, double dt) const
    {
        const std::size_t n = P.size();
#pragma omp parallel for schedule(static) if (n > 4096)
        for (std::size_t i = 0; i < n; ++i)
        {
            if (P.type[i] != std::uint8_t(ParticleType::fluid)) continue;
            const double f = factor(P.x[i], dt);
            P.u[i] *= f;
            P.w[i] *= f;
        }
    }

    static DampingZoneParameters read(const Dictionary& d)
    {
        DampingZoneParameters z;
        z.start = d.get<double>("start");
        z.end = d.get<double>("end");
        z.beta = d.getOrDefault<double>("beta", 40.0);
        if (!std::isfinite(z.start)) d.error("start", "must be a finite position [m]");
        if (!std::isfinite(z.end) || z.end == z.start)
            d.error("end", "must differ from start (the zone's length is |end - start|)");
        if (!(z.beta > 0 && std::isfinite(z.beta))) d.error("beta", "must be a positive rate [1/s]");
        d.checkKeys({"type"});
        return z;
    }
};

class DampingZone : public Stage
{
public:
    DampingZone(std::string name, const DampingZoneParameters& zone) : name_(std::move(name)), zone_(zone) {}

    const std::string& name() const override { return name_; }
    StageHook hook() const override { return StageHook::afterCorrector; }
    void run(StepContext& step) override { zone_.apply(step.particles, step.dt); }
    std::string describe() const override
    {
        char s[200];
        std::snprintf(s, sizeof s, "%s: damping zone from x = %g to %g m, beta = %g 1/s (Altomare et al. 2017)",
                      name_.c_str(), zone_.start, zone_.end, zone_.beta);
        return s;
    }
    const DampingZoneParameters& zone() const { return zone_; }

private:
    std::string name_;
    DampingZoneParameters zone_;
};

} // namespace swf
