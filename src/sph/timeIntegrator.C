#include "timeIntegrator.H"

#include "sphSolver.H"
#include "wallTreatment.H"

namespace swf {

namespace {

constexpr std::uint8_t fluidType = std::uint8_t(ParticleType::fluid);

// The half step of both schemes; DriftFirst: the position from v^n (symplectic).
template<bool DriftFirst>
void halfStep(SphSolver& solver, double dt)
{
    ParticleSet& P = solver.particlesForUpdate();
    SphFields& f = solver.fieldsForUpdate();
    const bool boundaryDensity = solver.schemes().wallTreatment->integratesDensity();
    const double half = 0.5 * dt;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        f.uOld[i] = P.u[i];
        f.wOld[i] = P.w[i];
        f.rhoOld[i] = P.rho[i];
        if (P.type[i] == fluidType)
        {
            if constexpr (DriftFirst)
            {
                P.x[i] += half * P.u[i];
                P.z[i] += half * P.w[i];
            }
            P.u[i] += half * f.ax[i];
            P.w[i] += half * f.az[i];
            if constexpr (!DriftFirst)
            {
                P.x[i] += half * P.u[i];
                P.z[i] += half * P.w[i];
            }
        }
        if (boundaryDensity || P.type[i] == fluidType) P.rho[i] += half * f.drhodt[i];
    }
}

} // namespace

void PredictorCorrector::predict(SphSolver& solver, double dt) const { halfStep<false>(solver, dt); }

void Symplectic::predict(SphSolver& solver, double dt) const { halfStep<true>(solver, dt); }

void TimeIntegrator::correct(SphSolver& solver, double dt) const
{
    ParticleSet& P = solver.particlesForUpdate();
    const SphFields& f = solver.fields();
    const bool boundaryDensity = solver.schemes().wallTreatment->integratesDensity();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.type[i] == fluidType)
        {
            P.u[i] = f.uOld[i] + dt * f.ax[i];
            P.w[i] = f.wOld[i] + dt * f.az[i];
        }
        if (boundaryDensity || P.type[i] == fluidType) P.rho[i] = f.rhoOld[i] + dt * f.drhodt[i];
    }
}

void TimeIntegrator::updatePositions(SphSolver& solver, double dt) const
{
    ParticleSet& P = solver.particlesForUpdate();
    const double half = 0.5 * dt;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == fluidType)
        {
            P.x[i] += half * P.u[i];
            P.z[i] += half * P.w[i];
        }
}

} // namespace swf
