#pragma once
// system/sphSchemes: every model and correction of the method, each chosen by name.
//
//   preset      paper;          // optional; the defaults below are then the paper's
//   kernel      quintic;        // quintic | wendlandC2
//   smoothingLengthRatio 1.33;  // h / dx
//   massRule    constant;       // constant (m = rho dx^2 at start) | numberDensity (paper: m_i = rho_i / sum_j W_ij)
//   kernelGradientCorrection { type bonetLok; minDeterminant 0.1;            // | none
//                              pressureGradient symmetric;   // | split (L on the difference part only, momentum.H)
//                              supportMeasure neighbourCount; // | moments: beta from N/max N or from tr(M)/2
//                              fullSupportFraction 0.65; blendFraction 0; }  // beta 0 below 0.65, ramp to 1 over 0
//   viscosity       { type laminar; }                                        // | artificial | laminarArtificial | none
//   densityFilter   { type shepard; }                                        // | none
//   densityDiffusion { type antuono; delta 0.1; }   // | fourtakas | none, see densityDiffusion.H
//   freeSurface     { type neighbourCount; threshold 0.65; }                 // | none
//   freeSurfaceVelocityCorrection { type ozbulut; epsilon 0.075; epsilonUnits dxInMetres; }  // | none
//                                   // epsilonUnits dxInMetres (paper's "0.075 dx", dx in m) | dimensionless
//   shifting        { type xu; coefficient 0.04; shiftFreeSurface no; }     // | none
//   wallTreatment   { type dynamic; clampDensity no; }  // dynamic (paper: continuity + EOS) | adami (Adami, Hu & Adams 2012)
//                                                       // | mdbc (English et al. 2022; clampDensity, slip noSlip | freeSlip: mdbcWall.H)
//                                                       // bodies { type mdbc; ... }: the moving bodies' own (wallsAndBodies.H)
//   timeIntegration { type symplectic; }                // | predictorCorrector (the paper, eq. 18)
//   soundSpeed      { reference waterDepth; coefficient 10; }   // reference: waterDepth | waveCelerity | flowSpeed
//                                   // waterDepth: c0 = coefficient sqrt(g d), d the waterDepth of constant/waveProperties
//                                   // (default, coefficient 10); waveCelerity: coefficient x lambda/T (paper, 40);
//                                   // flowSpeed needs `speed <m/s>;` (largest expected flow speed, classic coefficient 10)
//   timeStep        { CFL 0.4; velocity maxSpeed; }            // velocity: maxSpeed (default) | waveCelerity (paper;
//                                   // the default too when soundSpeed's reference is waveCelerity)
//   checks          { densityRange (0.8 1.2); }     // a density outside rho0*(min max) stops the run
//   neighbourList   { cacheGradientFactors auto; }  // | yes | no: less than half the memory, slower (gradientFactors.H)
//
// Presets: `paper` is every choice of the paper (numberDensity mass, bonetLok, laminar,
// shepard, neighbourCount 0.65, ozbulut 0.075 dxInMetres, xu 0.04, dynamic walls with
// the density clamped at rho0, predictor-corrector, 40 x celerity, CFL 0.4 with c0 + celerity). `default` is what the hydrostatic and
// wave tests showed to be stable and the most accurate at the least cost (README,
// "Stability" and "Speed against error"): the Wendland C2 kernel with h = 2 dx (the same
// support, 4 dx, as the paper's quintic with h = 1.33 dx, a 1.5 times larger time step, and
// higher waves), constant mass (it conserves mass), delta-SPH density diffusion (Antuono
// et al. 2010, delta 0.1) in place of the Shepard filter (the filter leaves a density noise
// of several per cent that damps the waves), the symplectic time integration, dynamic walls
// whose density may fall below rho0 (so that a decelerating flap holds its water; these
// three raise the wave at 2 lambda by 4.6 points and halve the decay along the tank at
// lambda/50: docs/validation.md, the ablation), no free-surface velocity correction (it damps
// the waves along the tank: 43 % of the height lost over 3 wavelengths at lambda/25), and
// no gradient correction or shifting (their truncated supports below the free surface
// grow spurious velocities in still water), and c0 = 10 sqrt(g d) with the time step from
// the largest speed (Monaghan 1994's c0 >= 10 x the largest flow speed, which in a wave tank
// is of the order of the shallow-water celerity sqrt(g d); DualSPHysics writes it as
// coefsound x sqrt(g h_swl): the waves of 40 x celerity at the gauge within a run's
// scatter, 38 % fewer steps, docs/validation.md). Any entry overrides its preset; an absent entry takes
// the preset's choice; `type none` builds nothing.

#include <memory>
#include <string>
#include <variant>

#include "densityDiffusion.H"
#include "densityFilter.H"
#include "dictionary.H"
#include "gradientCorrection.H"
#include "gradientFactors.H"
#include "kernel.H"
#include "registry.H"
#include "timeIntegrator.H"
#include "viscosity.H"
#include "wallTreatment.H"

namespace swf {

using KernelChoice = std::variant<QuinticKernel, WendlandC2Kernel, WendlandC4Kernel>;
using GradientCorrectionChoice =
    std::variant<NoKernelGradientCorrection, BonetLokCorrection, BonetLokSplitCorrection, BonetLokContinuityCorrection,
                 BonetLokHighPassContinuityCorrection>;
using ViscosityChoice = std::variant<LaminarViscosity, NoViscosity, ArtificialViscosity, LaminarArtificialViscosity,
                                     LaminarWallArtificialViscosity>;
using DensityFilterChoice = std::variant<ShepardDensityFilter, NoDensityFilter>;
using DensityDiffusionChoice = std::variant<NoDensityDiffusion, FourtakasDensityDiffusion, AntuonoDensityDiffusion>;

enum class MassRule { constant, numberDensity };
enum class EpsilonUnits { dxInMetres, dimensionless };

struct FreeSurfaceScheme
{
    bool detect = true;
    double threshold = 0.65;          // N_i < threshold * max_k N_k
};

struct FreeSurfaceCorrectionScheme
{
    bool enabled = true;
    double epsilon = 0.075;
    EpsilonUnits units = EpsilonUnits::dxInMetres;
    // The factor that multiplies delta v (physics.md eq. 16).
    double factor(double dx) const { return units == EpsilonUnits::dxInMetres ? epsilon * dx : epsilon; }
};

struct ShiftingScheme
{
    bool enabled = false;
    std::string type = "xu";          // xu | deltaPlus (shifting.H)
    double surfaceFraction = 0.9;     // deltaPlus: tangential only where N_i < this * max_k N_k
    bool taylorCorrection = true;     // deltaPlus: u, w, rho follow the shift to first order
    double coefficient = 0.04;        // beta of physics.md eq. 17
    bool shiftFreeSurface = false;
    double fullSupportFraction = 0.65;   // spare particles with N_i < this * max_k N_k
};

// The Shepard filter (eq. 15) applied to the state itself every `interval` steps, after
// the step (as DualSPHysics' and Colagrossi & Landrini's periodic reinitialisation).
struct DensityReinitialisationScheme
{
    bool enabled = false;
    int interval = 30;
};

struct SoundSpeedScheme
{
    std::string reference = "waterDepth";     // waterDepth | waveCelerity | flowSpeed
    double coefficient = 10;
    double speed = 0;                         // for flowSpeed
};

struct TimeStepScheme
{
    double CFL = 0.4;
    std::string velocity = "maxSpeed";        // maxSpeed | waveCelerity
};

// The member values below only initialise the object: read() sets every choice from the
// preset (see the comment above) and the dictionary's entries.
struct SphSchemes
{
    std::string preset = "default";
    std::string kernelName = "quintic";
    double smoothingLengthRatio = 1.33;
    MassRule massRule = MassRule::constant;
    GradientCorrectionChoice gradientCorrection = NoKernelGradientCorrection{};
    std::string viscosityName = "laminar";
    double artificialAlpha = 0.01;
    DensityFilterChoice densityFilter = ShepardDensityFilter{};
    DensityDiffusionChoice densityDiffusion = NoDensityDiffusion{};
    FreeSurfaceScheme freeSurface;
    FreeSurfaceCorrectionScheme freeSurfaceCorrection;
    ShiftingScheme shifting;
    std::shared_ptr<const WallTreatment> wallTreatment;        // set by read()
    std::shared_ptr<const TimeIntegrator> timeIntegration;     // set by read()
    DensityReinitialisationScheme densityReinitialisation;
    SoundSpeedScheme soundSpeed;
    TimeStepScheme timeStep;
    double densityMin = 0.8, densityMax = 1.2;
    GradientFactorChoice gradientFactors = CachedGradientFactors{};
    bool gradientFactorsAuto = true;    // chosen by chooseFor() from the particle count

    SphSchemes();     // dynamic walls and the predictor-corrector until read() says otherwise

    // Reads system/sphSchemes; refuses unknown names and combinations that cannot work.
    static SphSchemes read(const Dictionary& dict);

    // Settles the choices that depend on the case's size (cacheGradientFactors auto).
    void chooseFor(std::size_t particles);

    // One line per choice, for the log.
    std::string summary() const;
};

// The kernel and viscosity objects for a given h and nu (built once at start).
KernelChoice makeKernel(const SphSchemes& s, double h);
ViscosityChoice makeViscosity(const SphSchemes& s, double h, double nu, double c0);

// The registries of the model families (sphSchemes.C, the one file that maps names to
// types): one add() line per model.
struct ViscosityParameters
{
    double alpha = 0.01, h = 1, nu = 1e-6, c0 = 0;
};
const Registry<KernelChoice(double h)>& kernels();
const Registry<ViscosityChoice(const ViscosityParameters&)>& viscosities();
const Registry<std::shared_ptr<const WallTreatment>(const Dictionary&)>& wallTreatments();
const Registry<std::shared_ptr<const TimeIntegrator>(const Dictionary&)>& timeIntegrators();

} // namespace swf
