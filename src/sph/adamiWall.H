#pragma once
// Boundary particles' pressure and the velocity they show the fluid, after
//
//   wallTreatment { type adami; }    (Adami, Hu & Adams 2012, eqs. 22-28): from the fluid
//       neighbours only,
//         p_w = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf
//         rho_w = EOS^-1(p_w)
//         v~_w = 2 v_w - sum_f v_f W_wf / sum_f W_wf     (no-slip through the mirrored velocity)
//       A wall particle with no fluid neighbour keeps p = 0, rho = rho0.

#include <algorithm>
#include <cmath>
#include <vector>
#include <stdexcept>

#include "equationOfState.H"
#include "neighbourList.H"
#include "pairLoop.H"
#include "particleSet.H"
#include "sphFields.H"
#include "wallTreatment.H"

namespace swf {

// The sums of Adami et al.'s extrapolation over the fluid neighbours of a wall particle
// ([type_j == fluid] a factor, read from the particle type): sum W, sum p W, sum rho r W (x, z), sum v W (x, z).
struct AdamiWallSums
{
    static constexpr int sums = 6;
    const double* p = nullptr;
    const double* rho = nullptr;
    const double* u = nullptr;
    const double* w = nullptr;
    const std::uint8_t* type = nullptr;
    double* out = nullptr;     // 6 per particle

    struct Local
    {
        const AdamiWallSums& t;
        void start(double* s) const
        {
            for (int k = 0; k < sums; ++k) s[k] = 0;
        }
        template<class P>
        void pair(double* s, const P& q) const
        {
            const std::uint32_t j = q.j;
            const double W = q.W * typeFactor(t.type[j], ParticleType::fluid);
            s[0] += W;
            s[1] += t.p[j] * W;
            s[2] += t.rho[j] * q.ex * W;
            s[3] += t.rho[j] * q.ez * W;
            s[4] += t.u[j] * W;
            s[5] += t.w[j] * W;
        }
    };
    Local at(std::size_t) const { return {*this}; }
    template<class L>
    void finish(std::size_t i, const double* s, const L&) const
    {
        for (int k = 0; k < sums; ++k) out[6 * i + k] = s[k];
    }
};

// aBody(i, ax, az): acceleration of boundary particle i (zero for fixed walls). Only the
// boundary particles of `set` are written.
template<class Kernel, class BodyAcceleration>
void extrapolateWallPressure(const Kernel& kernel, const NeighbourList& nl, ParticleSet& P, SphFields& f,
                             const TaitEquationOfState& eos, double gx, double gz, const BodyAcceleration& aBody,
                             BoundarySet set = BoundarySet::all)
{
    const std::size_t n = P.size();
    if (f.uVisc.size() != n || f.wVisc.size() != n)
        throw std::logic_error("extrapolateWallPressure: SphFields has no ghost velocities (resize it for Adami walls)");
    std::vector<double>& sums = f.passSums;     // kept between steps: no allocation per step
    sums.resize(6 * n);
    const AdamiWallSums adami{P.p.data(), P.rho.data(), P.u.data(), P.w.data(), P.type.data(), sums.data()};
    forEachNeighbourhood(
        nl, n,
        [&](ParticleNeighbours& nb) {
            nb.evaluate<KernelValues::value>(kernel, P.x.data(), P.z.data());
            sumPairs<false>(nb, P.x.data(), P.z.data(), IdentityCorrection{}, adami);
        },
        [&](std::size_t i) { return inBoundarySet(set, P.type[i]); });
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!inBoundarySet(set, P.type[i])) continue;
        const double* s = sums.data() + 6 * i;
        const double sumW = s[0];
        if (sumW > 0)
        {
            double bx = 0, bz = 0;
            aBody(i, bx, bz);
            const double pw = (s[1] + (gx - bx) * s[2] + (gz - bz) * s[3]) / sumW;
            P.p[i] = pw;
            P.rho[i] = eos.density(std::max(pw, -0.9 * eos.B));
            f.uVisc[i] = 2.0 * P.u[i] - s[4] / sumW;
            f.wVisc[i] = 2.0 * P.w[i] - s[5] / sumW;
        }
        else
        {
            P.p[i] = 0;
            P.rho[i] = eos.rho0;
            f.uVisc[i] = P.u[i];
            f.wVisc[i] = P.w[i];
        }
    }
}

class AdamiWall : public WallTreatment
{
public:
    std::string typeName() const override { return "adami"; }
    bool integratesDensity() const override { return false; }
    bool ghostVelocities() const override { return true; }
    void apply(SphSolver& solver, BoundarySet set) const override;
};

} // namespace swf
