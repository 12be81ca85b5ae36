#pragma once
// Momentum (physics.md eq. 11) with the viscous term Pi_ij of eq. 12 (viscosity.H),
// a term of the force pass (pairLoop.H):
//   dv_i/dt = - L_i sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) g_ij + g,   g_ij = F_ij r_ij
// The viscous term sees the velocity `uv, wv` of each neighbour: the particle's own, or
// the ghost velocity of a wall treatment that mirrors it (Adami et al. 2012).

#include "gradientCorrection.H"
#include "pairLoop.H"
#include "viscosity.H"

namespace swf {

template<class Viscosity>
struct MomentumTerm
{
    static constexpr int sums = 2;
    Viscosity viscosity;
    const double* pOverRho2 = nullptr;
    const double* rho = nullptr;
    const double* m = nullptr;
    const double* uv = nullptr;
    const double* wv = nullptr;
    const double* c = nullptr;          // local sound speeds, when the viscosity reads them
    double* ax = nullptr;
    double* az = nullptr;
    double gx = 0, gz = 0;

    struct Local
    {
        Viscosity viscosity;
        const double* __restrict pOverRho2;
        const double* __restrict rho;
        const double* __restrict m;
        const double* __restrict uv;
        const double* __restrict wv;
        const double* __restrict c;
        double pI, rhoI, uvI, wvI, cI;
        void start(double* s) const { s[0] = s[1] = 0; }
        void pair(double* s, const Pair& p) const
        {
            const std::uint32_t j = p.j;
            PairState st{(uvI - uv[j]) * p.ex + (wvI - wv[j]) * p.ez, p.r2, rhoI, rho[j], 0, 0};
            if constexpr (Viscosity::needsSoundSpeed) { st.cI = cI; st.cJ = c[j]; }
            const double coef = m[j] * (pI + pOverRho2[j] + viscosity.Pi(st));
            s[0] -= coef * (p.F * p.ex);
            s[1] -= coef * (p.F * p.ez);
        }
    };
    Local at(std::size_t i) const
    {
        return {viscosity, pOverRho2, rho, m, uv, wv, c,
                pOverRho2[i], rho[i], uv[i], wv[i], Viscosity::needsSoundSpeed ? c[i] : 0.0};
    }
    void finish(std::size_t i, const double* s, const CorrectionMatrix& L) const
    {
        double accX = s[0], accZ = s[1];
        applyCorrection(L.xx, L.xz, L.zz, accX, accZ);
        ax[i] = accX + gx;
        az[i] = accZ + gz;
    }
};

} // namespace swf
