#include "timeIntegrator.H"

#include "particleSet.H"
#include "sphFields.H"

namespace swf {

namespace {

constexpr std::uint8_t fluidType = std::uint8_t(ParticleType::fluid);

// The half step of both schemes; DriftFirst: the position from v^n (symplectic).
template<bool DriftFirst>
void halfStep(IntegrationState& s, double dt)
{
    const double half = 0.5 * dt;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < s.n; ++i)
    {
        s.uOld[i] = s.u[i];
        s.wOld[i] = s.w[i];
        s.rhoOld[i] = s.rho[i];
        if (s.type[i] == fluidType)
        {
            if constexpr (DriftFirst)
            {
                s.x[i] += half * s.u[i];
                s.z[i] += half * s.w[i];
            }
            s.u[i] += half * s.ax[i];
            s.w[i] += half * s.az[i];
            if constexpr (!DriftFirst)
            {
                s.x[i] += half * s.u[i];
                s.z[i] += half * s.w[i];
            }
        }
        if (s.boundaryDensity || s.type[i] == fluidType) s.rho[i] += half * s.drhodt[i];
    }
}

} // namespace

IntegrationState IntegrationState::of(ParticleSet& P, SphFields& f, bool boundaryDensity)
{
    return {P.size(), P.x.data(), P.z.data(), P.u.data(), P.w.data(), P.rho.data(),
            f.ax.data(), f.az.data(), f.drhodt.data(), f.uOld.data(), f.wOld.data(), f.rhoOld.data(),
            P.type.data(), boundaryDensity};
}

void PredictorCorrector::predict(IntegrationState& s, double dt) const { halfStep<false>(s, dt); }

void Symplectic::predict(IntegrationState& s, double dt) const { halfStep<true>(s, dt); }

void TimeIntegrator::correct(IntegrationState& s, double dt) const
{
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < s.n; ++i)
    {
        if (s.type[i] == fluidType)
        {
            s.u[i] = s.uOld[i] + dt * s.ax[i];
            s.w[i] = s.wOld[i] + dt * s.az[i];
        }
        if (s.boundaryDensity || s.type[i] == fluidType) s.rho[i] = s.rhoOld[i] + dt * s.drhodt[i];
    }
}

void TimeIntegrator::updatePositions(IntegrationState& s, double dt) const
{
    const double half = 0.5 * dt;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < s.n; ++i)
        if (s.type[i] == fluidType)
        {
            s.x[i] += half * s.u[i];
            s.z[i] += half * s.w[i];
        }
}

} // namespace swf
