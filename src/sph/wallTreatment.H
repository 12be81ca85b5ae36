#pragma once
// Boundary particles' pressure and the velocity they show the fluid.
//
//   wallTreatment { type dynamic; }  (the paper, as Crespo et al. 2007's dynamic boundary
//       particles): boundary density integrated by the continuity equation, pressure from
//       the equation of state, the wall's own velocity in the viscous term (no-slip);
//       the density is kept at or above rho0 (no suction through the wall, as DualSPHysics).
//   wallTreatment { type adami; }    (Adami, Hu & Adams 2012, eqs. 22-28): from the fluid
//       neighbours only,
//         p_w = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf
//         rho_w = EOS^-1(p_w)
//         v~_w = 2 v_w - sum_f v_f W_wf / sum_f W_wf     (no-slip through the mirrored velocity)
//       A wall particle with no fluid neighbour keeps p = 0, rho = rho0.

#include <cmath>
#include <stdexcept>

#include "equationOfState.H"
#include "neighbourList.H"
#include "particleSet.H"
#include "sphFields.H"

namespace swf {

// aBody(i, ax, az): acceleration of boundary particle i (zero for fixed walls).
template<class Kernel, class BodyAcceleration>
void extrapolateWallPressure(const Kernel& kernel, const NeighbourList& nl, ParticleSet& P, SphFields& f,
                             const TaitEquationOfState& eos, double gx, double gz, const BodyAcceleration& aBody)
{
    const std::size_t n = P.size();
    const double* x = P.x.data();
    const double* z = P.z.data();
    if (f.uVisc.size() != n || f.wVisc.size() != n)
        throw std::logic_error("extrapolateWallPressure: SphFields has no ghost velocities (resize it for Adami walls)");
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (P.type[i] == std::uint8_t(ParticleType::fluid)) continue;
        double sumW = 0, sumPW = 0, sumRhoRx = 0, sumRhoRz = 0, sumUW = 0, sumWW = 0;
        std::uint32_t js[NeighbourList::maxNeighbours];
        const int count = nl.gather(i, js);
        for (int k = 0; k < count; ++k)
        {
            const std::uint32_t j = js[k];
            if (P.type[j] != std::uint8_t(ParticleType::fluid)) continue;
            const double ex = x[i] - x[j], ez = z[i] - z[j];
            const double W = kernel.W(std::sqrt(ex * ex + ez * ez));
            sumW += W;
            sumPW += P.p[j] * W;
            sumRhoRx += P.rho[j] * ex * W;
            sumRhoRz += P.rho[j] * ez * W;
            sumUW += P.u[j] * W;
            sumWW += P.w[j] * W;
        }
        if (sumW > 0)
        {
            double bx = 0, bz = 0;
            aBody(i, bx, bz);
            const double pw = (sumPW + (gx - bx) * sumRhoRx + (gz - bz) * sumRhoRz) / sumW;
            P.p[i] = pw;
            P.rho[i] = eos.density(std::max(pw, -0.9 * eos.B));
            f.uVisc[i] = 2.0 * P.u[i] - sumUW / sumW;
            f.wVisc[i] = 2.0 * P.w[i] - sumWW / sumW;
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

} // namespace swf
