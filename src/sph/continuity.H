#pragma once
// Continuity (physics.md eq. 10), a term of the force pass (pairLoop.H):
//   drho_i/dt = sum_j m_j v_ij . grad~_i W_ij,   grad~ = L_i grad (eq. 13)
// L_i is the same for all of i's pairs, so the pairs are summed with the plain gradient
// g_ij = F_ij r_ij and L_i is applied to the sums:
//   drho_i/dt = Lxx Sxx + Lxz Sxz + Lzz Szz,
//   Sxx = sum m_j u_ij gx,  Szz = sum m_j w_ij gz,  Sxz = sum m_j (u_ij gz + w_ij gx)
// (Sxz only with the correction: without it L is the identity).
// HighPass (meanTime / meanPeriods, gradientCorrection.H): the increment of the correction,
// c_i = Lxx Sxx + Lxz Sxz + Lzz Szz - (Sxx + Szz), is stored for the running mean's update
// after the step, and drho_i/dt = Sxx + Szz + c_i - cbar_i with the mean cbar_i of the
// particle (ParticleSet::continuityCorrectionMean).

#include <cstdint>
#include <vector>

#include "gradientCorrection.H"
#include "pairLoop.H"
#include "particleSet.H"

namespace swf {

template<bool Corrected, bool HighPass = false>
struct ContinuityTerm
{
    static_assert(Corrected || !HighPass, "the high-pass form is a form of the corrected term");
    static constexpr int sums = Corrected ? 3 : 2;
    const double* u = nullptr;
    const double* w = nullptr;
    const double* m = nullptr;
    double* drhodt = nullptr;
    const double* correctionMean = nullptr;   // HighPass: each particle's running mean of the increment
    double* increment = nullptr;              // HighPass: the increment c_i, for the mean's update

    struct Local
    {
        const double* __restrict u;
        const double* __restrict w;
        const double* __restrict m;
        double ui, wi;
        void start(double* s) const
        {
            for (int k = 0; k < sums; ++k) s[k] = 0;
        }
        void pair(double* s, const Pair& p) const
        {
            const double gX = p.F * p.ex, gZ = p.F * p.ez;
            const double du = ui - u[p.j], dw = wi - w[p.j], mj = m[p.j];
            s[0] += mj * du * gX;
            s[1] += mj * dw * gZ;
            if constexpr (Corrected) s[2] += mj * (du * gZ + dw * gX);
        }
    };
    Local at(std::size_t i) const { return {u, w, m, u[i], w[i]}; }
    void finish(std::size_t i, const double* s, const CorrectionMatrix& L) const
    {
        if constexpr (HighPass)
        {
            const double plain = s[0] + s[1];
            const double c = L.xx * s[0] + L.xz * s[2] + L.zz * s[1] - plain;
            increment[i] = c;
            drhodt[i] = plain + c - correctionMean[i];
        }
        else if constexpr (Corrected) drhodt[i] = L.xx * s[0] + L.xz * s[2] + L.zz * s[1];
        else drhodt[i] = s[0] + s[1];
    }
};

// The high-pass form's running mean, once a step from the increments of the step's last
// evaluation: cbar_i <- cbar_i + (dt / T) (c_i - cbar_i) for the fluid particles.
inline void updateContinuityCorrectionMean(std::vector<double>& mean, const std::vector<double>& increment,
                                           const std::vector<std::uint8_t>& type, double weight)
{
    const std::size_t n = mean.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (type[i] == std::uint8_t(ParticleType::fluid)) mean[i] += weight * (increment[i] - mean[i]);
}

} // namespace swf
