#pragma once
// Kernel gradient correction, chosen in system/sphSchemes:
//
//   kernelGradientCorrection { type bonetLok; minDeterminant 0.1; }     // or: type none;
//
// bonetLok (Bonet & Lok 1999, physics.md eqs. 13-14): grad~_i W_ij = L_i grad_i W_ij with
//   L_i = [ - sum_j V_j r_ij (x) grad_i W_ij ]^-1,   V_j = 1 / sum_k W_jk,
// so that the gradient of a linear field is exact. The bracket is symmetric (radial
// kernel), so L is held as (xx, xz, zz). Where it is ill-conditioned (det below
// minDeterminant; about 1 for a full support) or the support is truncated
// (N_i < fullSupportFraction * max_k N_k; 0.65, the free-surface rule, by default),
// L falls back to the identity:
//   kernelGradientCorrection { type bonetLok; minDeterminant 0.1; fullSupportFraction 0.65; }
// blendFraction b > 0 ramps the correction in instead of switching it on: with
// beta = clamp((N_i - f max N)/(b max N), 0, 1), L_i = I + beta (M^-1 - I), so the rows
// below the free surface, whose support is truncated, get a partial correction and the
// still water is not pushed by the correction's loss of antisymmetry there:
//   kernelGradientCorrection { type bonetLok; fullSupportFraction 0.75; blendFraction 0.2; }
// pressureGradient split applies L_i to the difference part of the momentum equation's
// pressure term only (momentum.H): that part, corrected, is exact for a linear pressure
// (the hydrostatic field included) at any support, and the rest of the symmetric form, the
// p_i term that keeps the particles spread and the free surface held, is left as it is:
//   kernelGradientCorrection { type bonetLok; pressureGradient split; fullSupportFraction 0.65; blendFraction 0.2; }
// pressureGradient symmetric (the default) applies L_i to the whole symmetric form.
// apply continuity corrects the continuity equation alone (eq. 10 with grad~, eq. 11 with
// the plain gradient): drho_i/dt is then exact for a linear velocity field wherever L_i is
// applied, while the momentum equation keeps the symmetric form that holds still water
// (water at rest has no continuity term, so the still tank is untouched). On a disordered
// or truncated support the plain gradient weighs the components of grad v unevenly, and a
// divergence-free wave field gets a density rate it should not have, which the density
// diffusion then takes out of the wave (docs/validation.md, "The energy budget"):
//   kernelGradientCorrection { type bonetLok; apply continuity; }
// fullSupportFraction 0 applies it at every particle whose det M passes minDeterminant,
// the free surface included.
// meanTime T [s] (or meanPeriods n: T = n wave periods of the wavemaker) takes the
// correction's running mean out of the continuity equation (the high-pass form). With the
// plain gradient drho_i/dt = sum_j m_j v_ij . grad_i W_ij is the time derivative of the
// summation density sum_j m_j W_ij, so the density integrated from it is the one the
// particles' configuration has; with L_i it is not a time derivative of anything, and under
// a steep wave the rows below the surface (where L_i changes along the orbits) integrate,
// with the density diffusion, a density that drifts from the configuration's period after
// period: a mean pressure error that drives a growing circulation (docs/validation.md,
// "The continuity correction as the default: withdrawn"). With the increment
// c_i = drho_i/dt(L_i) - drho_i/dt(I) and its running mean over T,
//   cbar_i <- cbar_i + (dt / T) (c_i - cbar_i)     once a step, from the corrector's c_i,
//   drho_i/dt = drho_i/dt(I) + c_i - cbar_i,
// the correction acts on what changes within T and its mean, the drift, is left to the
// plain equation. A first-order filter of time constant T passes a motion of period P with
// the gain w T / sqrt(1 + (w T)^2), w = 2 pi / P, and a phase lead of atan(1 / (w T)): 0.99
// and 9 degrees for T = P, 0.84 and 32 degrees for T = P/4. The default preset takes T = P/4:
// both read the same at lambda/50 (Table 1), but with T = P a slow forward current grew near
// the surface over 40 periods at lambda/40 and stopped the run (docs/validation.md).
// cbar_i is a particle's state: it moves with the particle, is written to the time folders
// (continuityCorrectionMean) and read back on a restart.
//   kernelGradientCorrection { type bonetLok; apply continuity; meanPeriods 0.25; }
// none: grad~ = grad, and L is never computed.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace swf {

struct NoKernelGradientCorrection
{
    static constexpr const char* typeName = "none";
    static constexpr bool enabled = false;
    static constexpr bool splitPressure = false;
    static constexpr bool correctsMomentum = true;
};

struct BonetLokCorrection
{
    static constexpr const char* typeName = "bonetLok";
    static constexpr bool enabled = true;
    static constexpr bool splitPressure = false;
    static constexpr bool correctsMomentum = true;
    double minDeterminant = 0.1;
    double fullSupportFraction = 0.65;   // correct only where the support measure >= this * its full value
    double blendFraction = 0;            // L = I + beta (M^-1 - I), beta from 0 there to 1 at
                                         // (fullSupportFraction + blendFraction) * the full value
    // The support measure the fractions apply to: the neighbour count N_i against max_k N_k
    // (a whole number: beta jumps when a neighbour enters or leaves the support), or
    // tr(M_i)/2, the moments of eq. 14 (1 for a full support, continuous in the positions).
    bool momentsMeasure = false;
    double minNeighbours = 0;            // fullSupportFraction * max_k N_k (or * 1), set every evaluation
    double blendNeighbours = 0;          // blendFraction * max_k N_k (or * 1), set every evaluation

    // beta_i: 0 below minNeighbours, ramped to 1 over blendNeighbours (a step without blend).
    double weight(double measure) const
    {
        if (measure < minNeighbours) return 0.0;
        return blendNeighbours > 0 ? std::min(1.0, (measure - minNeighbours) / blendNeighbours) : 1.0;
    }
};

// The same correction applied to the difference part of the pressure term (momentum.H).
struct BonetLokSplitCorrection : BonetLokCorrection
{
    static constexpr const char* typeName = "bonetLok (pressureGradient split)";
    static constexpr bool splitPressure = true;
};

// The same correction applied to the continuity equation only (apply continuity).
struct BonetLokContinuityCorrection : BonetLokCorrection
{
    static constexpr const char* typeName = "bonetLok (continuity only)";
    static constexpr bool correctsMomentum = false;
    static constexpr bool highPass = false;
    double meanTime = 0;      // the high-pass form's averaging time [s] (highPass only)
    double meanPeriods = 0;   // or this many wave periods of the wavemaker (set into meanTime by the solver)
    bool presetChoice = false;   // the default preset's: no correction where there is no wavemaker
};

// The same with the correction's own mean rate taken out (meanTime T > 0).
struct BonetLokHighPassContinuityCorrection : BonetLokContinuityCorrection
{
    static constexpr const char* typeName = "bonetLok (continuity only, high-pass)";
    static constexpr bool highPass = true;
};

// L_i = [[xx, xz], [xz, zz]]; the identity by default.
struct CorrectionMatrix
{
    double xx = 1, xz = 0, zz = 1;
};

// A pass term that the correction leaves alone: its finish sees the identity, whatever
// L_i the pass's correction computed for the other terms.
template<class Term>
struct Uncorrected
{
    static constexpr int sums = Term::sums;
    Term term;
    auto at(std::size_t i) const { return term.at(i); }
    void finish(std::size_t i, const double* s, const CorrectionMatrix&) const { term.finish(i, s, CorrectionMatrix{}); }
};

// Corrected gradient components from L (xx, xz, zz) and the plain gradient (gx, gz).
inline void applyCorrection(double Lxx, double Lxz, double Lzz, double& gx, double& gz)
{
    const double cx = Lxx * gx + Lxz * gz;
    const double cz = Lxz * gx + Lzz * gz;
    gx = cx;
    gz = cz;
}

// -- As the first argument of a pair pass (pairLoop.H) ----------------------------

// No correction: L_i = I, nothing summed.
struct IdentityCorrection
{
    static constexpr int sums = 0;
    struct Local
    {
        void start(double*) const {}
        template<class P>
        void pair(double*, const P&) const {}
    };
    Local at(std::size_t) const { return {}; }
    CorrectionMatrix finish(std::size_t, const double*) const { return {}; }
};

// The moments M = - sum_j V_j F_ij r_ij (x) r_ij of eq. 14, summed with the pass's terms,
// and L_i = M^-1 from them: the identity where the support is not full (N_i below
// minNeighbours) or M is ill-conditioned (det <= minDeterminant).
struct CorrectionMoments
{
    static constexpr int sums = 3;
    BonetLokCorrection correction;
    const double* V = nullptr;
    const std::uint32_t* N = nullptr;

    struct Local
    {
        const double* __restrict V;
        void start(double* s) const { s[0] = s[1] = s[2] = 0; }
        template<class P>
        void pair(double* s, const P& p) const
        {
            const double sV = -V[p.j] * p.F;
            s[0] += sV * p.ex * p.ex;
            s[1] += sV * p.ex * p.ez;
            s[2] += sV * p.ez * p.ez;
        }
    };
    Local at(std::size_t) const { return {V}; }
    CorrectionMatrix finish(std::size_t i, const double* s) const
    {
        CorrectionMatrix L;
        const double Mxx = s[0], Mxz = s[1], Mzz = s[2];
        const double det = Mxx * Mzz - Mxz * Mxz;
        const double measure = correction.momentsMeasure ? 0.5 * (Mxx + Mzz) : double(N[i]);
        if (measure >= correction.minNeighbours && det > correction.minDeterminant)
        {
            L.xx = Mzz / det;
            L.xz = -Mxz / det;
            L.zz = Mxx / det;
            if (correction.blendNeighbours > 0)
            {
                const double beta = correction.weight(measure);
                L.xx = 1.0 + beta * (L.xx - 1.0);
                L.xz = beta * L.xz;
                L.zz = 1.0 + beta * (L.zz - 1.0);
            }
        }
        return L;
    }
};

} // namespace swf
