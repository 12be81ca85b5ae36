#include "sphSchemes.H"

#include <sstream>

#include "adamiWall.H"
#include "dynamicWall.H"
#include "error.H"
#include "mdbcWall.H"
#include "wallsAndBodies.H"

namespace swf {

// -- The registries: one line per model ------------------------------------------------

const Registry<KernelChoice(double)>& kernels()
{
    static const auto r = [] {
        Registry<KernelChoice(double)> reg("kernel");
        reg.add("quintic", [](double h) { return KernelChoice{QuinticKernel(h)}; }, "Morris et al. 1997, support 3h");
        reg.add("wendlandC2", [](double h) { return KernelChoice{WendlandC2Kernel(h)}; }, "Wendland 1995, support 2h");
        reg.add("wendlandC4", [](double h) { return KernelChoice{WendlandC4Kernel(h)}; }, "Wendland 1995, C4, support 2h");
        return reg;
    }();
    return r;
}

const Registry<ViscosityChoice(const ViscosityParameters&)>& viscosities()
{
    using P = const ViscosityParameters&;
    static const auto r = [] {
        Registry<ViscosityChoice(P)> reg("viscosity type");
        const auto laminar = [](P v) { return LaminarViscosity{v.nu, 0.01 * v.h * v.h}; };
        const auto artificial = [](P v) { return ArtificialViscosity{v.alpha, v.h, 0.01 * v.h * v.h}; };
        reg.add("laminar", [=](P v) { return ViscosityChoice{laminar(v)}; }, "Monaghan 2005 / Cleary, eq. 12");
        reg.add("artificial", [=](P v) { return ViscosityChoice{artificial(v)}; }, "Monaghan & Kos 1999");
        reg.add("laminarArtificial",
                [=](P v) { return ViscosityChoice{LaminarArtificialViscosity{laminar(v), artificial(v)}}; });
        reg.add("laminarWallArtificial",
                [=](P v) {
                    const LaminarViscosity l = laminar(v);     // the laminar part's nu and eta^2
                    return ViscosityChoice{LaminarWallArtificialViscosity{l.nu, l.eta2, 2.0 * v.alpha * v.c0 * v.h}};
                },
                "laminar; Monaghan & Kos artificial on fluid-wall pairs only");
        reg.add("none", [](P) { return ViscosityChoice{NoViscosity{}}; });
        return reg;
    }();
    return r;
}

const Registry<std::shared_ptr<const WallTreatment>(const Dictionary&)>& wallTreatments()
{
    using D = const Dictionary&;
    static const auto r = [] {
        Registry<std::shared_ptr<const WallTreatment>(D)> reg("wallTreatment type");
        reg.add("dynamic", [](D d) {
            return std::make_shared<const DynamicWall>(d.getOrDefault<bool>("clampDensity", true));
        }, "Crespo et al. 2007 (the paper)");
        reg.add("adami", [](D) { return std::make_shared<const AdamiWall>(); }, "Adami, Hu & Adams 2012");
        reg.add("mdbc", [](D d) {
            MdbcParameters m;
            m.clampDensity = d.getOrDefault<bool>("clampDensity", true);
            m.freeSlip = d.getWordOrDefault("slip", {"noSlip", "freeSlip"}, "noSlip") == "freeSlip";
            m.mirroredVelocity =
                d.getWordOrDefault("boundaryVelocity", {"wall", "mirrored"}, "wall") == "mirrored";
            m.determinantLimit = d.getOrDefault<double>("determinantLimit", 1e-3);
            if (!(m.determinantLimit > 0 && m.determinantLimit < 1))
                d.error("determinantLimit", "must be in (0, 1) (1e-3 is usual; det A is about 1 for a full support)");
            return std::make_shared<const MdbcWall>(m);
        }, "English et al. 2022 (modified dynamic boundary condition)");
        return reg;
    }();
    return r;
}

const Registry<std::shared_ptr<const TimeIntegrator>(const Dictionary&)>& timeIntegrators()
{
    using D = const Dictionary&;
    static const auto r = [] {
        Registry<std::shared_ptr<const TimeIntegrator>(D)> reg("timeIntegration type");
        reg.add("predictorCorrector", [](D) { return std::make_shared<const PredictorCorrector>(); },
                "the paper, eq. 18");
        reg.add("symplectic", [](D) { return std::make_shared<const Symplectic>(); }, "position Verlet");
        return reg;
    }();
    return r;
}

namespace {

using D = const Dictionary&;

const Registry<GradientCorrectionChoice(D)>& gradientCorrections()
{
    static const auto r = [] {
        Registry<GradientCorrectionChoice(D)> reg("kernelGradientCorrection type");
        reg.add("bonetLok", [](D sd) {
            BonetLokCorrection c;
            c.minDeterminant = sd.getOrDefault<double>("minDeterminant", 0.1);
            c.fullSupportFraction = sd.getOrDefault<double>("fullSupportFraction", 0.65);
            c.blendFraction = sd.getOrDefault<double>("blendFraction", 0.0);
            // Above 1 no particle qualifies: the correction is computed and never applied;
            // 0 corrects every particle whose det M passes minDeterminant.
            if (!(c.fullSupportFraction >= 0 && c.fullSupportFraction <= 2))
                sd.error("fullSupportFraction", "must be in [0, 2] (a fraction of the support measure's full value)");
            if (!(c.blendFraction >= 0 && c.blendFraction <= 1))
                sd.error("blendFraction", "must be in [0, 1] (a fraction of the support measure's full value)");
            c.momentsMeasure =
                sd.getWordOrDefault("supportMeasure", {"neighbourCount", "moments"}, "neighbourCount") == "moments";
            if (sd.getWordOrDefault("apply", {"momentumAndContinuity", "continuity"}, "momentumAndContinuity") ==
                "continuity")
            {
                if (sd.found("pressureGradient"))
                    sd.error("pressureGradient", "names the momentum equation's correction, which apply continuity "
                                                 "leaves uncorrected: remove one of the two");
                BonetLokContinuityCorrection cc{c};
                cc.meanTime = sd.getOrDefault<double>("meanTime", 0.0);
                cc.meanPeriods = sd.getOrDefault<double>("meanPeriods", 0.0);
                if (!(cc.meanTime >= 0)) sd.error("meanTime", "must be zero (off) or positive [s]");
                if (!(cc.meanPeriods >= 0)) sd.error("meanPeriods", "must be zero (off) or positive (wave periods)");
                if (cc.meanTime > 0 && cc.meanPeriods > 0)
                    sd.error("meanPeriods", "and meanTime both set the averaging time: give one");
                if (cc.meanTime > 0 || cc.meanPeriods > 0)
                    return GradientCorrectionChoice{BonetLokHighPassContinuityCorrection{cc}};
                return GradientCorrectionChoice{cc};
            }
            for (const char* key : {"meanTime", "meanPeriods"})
                if (sd.found(key)) sd.error(key, "is the continuity equation's correction's: it needs apply continuity");
            if (sd.getWordOrDefault("pressureGradient", {"symmetric", "split"}, "symmetric") == "split")
                return GradientCorrectionChoice{BonetLokSplitCorrection{c}};
            return GradientCorrectionChoice{c};
        });
        reg.add("none", [](D) { return GradientCorrectionChoice{NoKernelGradientCorrection{}}; });
        return reg;
    }();
    return r;
}

const Registry<ShiftingScheme(D)>& shiftings()
{
    static const auto r = [] {
        Registry<ShiftingScheme(D)> reg("shifting type");
        reg.add("xu", [](D sd) {
            ShiftingScheme sh;
            sh.enabled = true;
            sh.type = "xu";
            sh.coefficient = sd.getOrDefault<double>("coefficient", 0.04);
            sh.shiftFreeSurface = sd.getOrDefault<bool>("shiftFreeSurface", false);
            sh.fullSupportFraction = sd.getOrDefault<double>("fullSupportFraction", 0.65);
            if (!(sh.coefficient > 0 && sh.coefficient <= 0.5))
                sd.error("coefficient", "must be between 0 and 0.5 (typical 0.01-0.1)");
            return sh;
        }, "Xu et al. 2009 (the paper, eq. 17)");
        reg.add("deltaPlus", [](D sd) {
            ShiftingScheme sh;
            sh.enabled = true;
            sh.type = "deltaPlus";
            sh.shiftFreeSurface = true;     // tangentially: see shifting.H
            sh.coefficient = sd.getOrDefault<double>("coefficient", 1.0);
            sh.surfaceFraction = sd.getOrDefault<double>("surfaceFraction", 0.9);
            sh.taylorCorrection = sd.getOrDefault<bool>("taylorCorrection", true);
            if (!(sh.coefficient > 0 && sh.coefficient <= 5)) sd.error("coefficient", "must be in (0, 5] (1 in Sun et al. 2017)");
            if (!(sh.surfaceFraction > 0 && sh.surfaceFraction <= 1))
                sd.error("surfaceFraction", "must be in (0, 1] (a fraction of the largest neighbour count)");
            return sh;
        }, "Sun et al. 2017 (delta+-SPH), tangential at the free surface");
        reg.add("none", [](D) { return ShiftingScheme{}; });
        return reg;
    }();
    return r;
}

const Registry<DensityFilterChoice(D)>& densityFilters()
{
    static const auto r = [] {
        Registry<DensityFilterChoice(D)> reg("densityFilter type");
        reg.add("shepard", [](D) { return DensityFilterChoice{ShepardDensityFilter{}}; });
        reg.add("none", [](D) { return DensityFilterChoice{NoDensityFilter{}}; });
        return reg;
    }();
    return r;
}

const Registry<DensityDiffusionChoice(D)>& densityDiffusions()
{
    static const auto r = [] {
        Registry<DensityDiffusionChoice(D)> reg("densityDiffusion type");
        reg.add("none", [](D) { return DensityDiffusionChoice{NoDensityDiffusion{}}; });
        reg.add("fourtakas", [](D sd) {
            FourtakasDensityDiffusion dd;
            dd.delta = sd.getOrDefault<double>("delta", 0.1);
            if (!(dd.delta > 0 && dd.delta <= 1)) sd.error("delta", "must be in (0, 1]; 0.1 is usual");
            return DensityDiffusionChoice{dd};
        }, "Molteni & Colagrossi 2009 with Fourtakas et al. 2019's hydrostatic part");
        reg.add("antuono", [](D sd) {
            AntuonoDensityDiffusion dd;
            dd.delta = sd.getOrDefault<double>("delta", 0.1);
            if (!(dd.delta > 0 && dd.delta <= 1)) sd.error("delta", "must be in (0, 1]; 0.1 is usual");
            return DensityDiffusionChoice{dd};
        }, "delta-SPH, Antuono et al. 2010 (renormalised density gradient)");
        return reg;
    }();
    return r;
}

// A model entry is `name { type <word>; ... }`; returns its type (or `deflt` when absent).
std::string modelType(const Dictionary& d, const std::string& key, const std::vector<std::string>& valid,
                      const std::string& deflt)
{
    if (!d.found(key)) return deflt;
    if (!d.isDict(key))
        d.error(key, "expected a sub-dictionary: " + key + " { type " + valid.front() + "; }");
    const Dictionary& sub = d.subDict(key);
    const std::string type = sub.getWord("type", valid);
    // A model switched off keeps its options in the file without complaint.
    if (type == "none") sub.checkKeys(sub.keys());
    return type;
}

// The model of entry `key` (`key { type <name>; ... }`), from its family's registry;
// `deflt` when the entry is absent. Its sub-dictionary then refuses unknown keywords.
template<class Product>
Product selectModel(const Dictionary& d, const std::string& key, const Registry<Product(D)>& family,
                    const std::string& deflt)
{
    const std::string type = modelType(d, key, family.names(), deflt);
    const Dictionary& sd = d.subDictOrEmpty(key);
    Product p = family.make(type, sd);
    if (d.found(key)) sd.checkNoUnknownKeys();
    return p;
}

} // namespace

SphSchemes::SphSchemes()
    : wallTreatment(std::make_shared<const DynamicWall>(true)),
      timeIntegration(std::make_shared<const PredictorCorrector>())
{
}

SphSchemes SphSchemes::read(const Dictionary& d)
{
    SphSchemes s;
    s.preset = d.getWordOrDefault("preset", {"default", "paper"}, "default");
    const bool paper = s.preset == "paper";
    if (paper) s.massRule = MassRule::numberDensity;

    s.kernelName = d.getWordOrDefault("kernel", kernels().names(), paper ? "quintic" : "wendlandC2");
    s.smoothingLengthRatio = d.getOrDefault<double>("smoothingLengthRatio", paper ? 1.33 : 2.0);
    if (!(s.smoothingLengthRatio >= 0.8 && s.smoothingLengthRatio <= 3))
        d.error("smoothingLengthRatio", "h/dx must be between 0.8 and 3");

    const std::string mass = d.getWordOrDefault("massRule", {"constant", "numberDensity"},
                                                paper ? "numberDensity" : "constant");
    s.massRule = mass == "constant" ? MassRule::constant : MassRule::numberDensity;

    // The default preset corrects the continuity equation alone, with the correction's running
    // mean over a quarter of the wave period taken out (gradientCorrection.H; docs/validation.md,
    // "The high-pass continuity correction"): the corrected equation alone grows a mean
    // circulation under a steep wave, and a mean over one period still let a slow forward
    // current grow near the surface over 40 periods. Without a wavemaker the solver drops it.
    if (!paper && !d.found("kernelGradientCorrection"))
    {
        BonetLokContinuityCorrection c;
        c.meanPeriods = 0.25;
        c.presetChoice = true;
        s.gradientCorrection = BonetLokHighPassContinuityCorrection{c};
    }
    else
        s.gradientCorrection =
            selectModel(d, "kernelGradientCorrection", gradientCorrections(), paper ? "bonetLok" : "none");

    // The default preset: laminar, with the artificial term on fluid-wall pairs (alpha 0.1), a
    // wall friction that stops the slip along the walls in still water (docs/validation.md,
    // "Still water: the walls' slip"); the paper's laminar viscosity in the paper preset.
    constexpr double wallFrictionAlpha = 0.1;
    s.viscosityName = modelType(d, "viscosity", viscosities().names(), paper ? "laminar" : "laminarWallArtificial");
    if (s.viscosityName == "laminarWallArtificial") s.artificialAlpha = wallFrictionAlpha;
    if (d.found("viscosity"))
    {
        const Dictionary& sd = d.subDict("viscosity");
        if (s.viscosityName == "laminarWallArtificial")
        {
            s.artificialAlpha = sd.getOrDefault<double>("alpha", wallFrictionAlpha);
            if (!(s.artificialAlpha > 0)) sd.error("alpha", "must be positive");
        }
        else if (s.viscosityName == "artificial" || s.viscosityName == "laminarArtificial")
        {
            s.artificialAlpha = sd.get<double>("alpha");
            if (!(s.artificialAlpha > 0)) sd.error("alpha", "must be positive");
        }
        sd.checkNoUnknownKeys();
    }

    s.densityFilter = selectModel(d, "densityFilter", densityFilters(), paper ? "shepard" : "none");
    // Density diffusion (not in the paper).
    s.densityDiffusion = selectModel(d, "densityDiffusion", densityDiffusions(), paper ? "none" : "antuono");

    // Free surface detection.
    s.freeSurface.detect = modelType(d, "freeSurface", {"neighbourCount", "none"}, "neighbourCount") != "none";
    if (d.found("freeSurface"))
    {
        const Dictionary& sd = d.subDict("freeSurface");
        if (s.freeSurface.detect)
        {
            s.freeSurface.threshold = sd.getOrDefault<double>("threshold", 0.65);
            if (!(s.freeSurface.threshold > 0 && s.freeSurface.threshold < 1))
                sd.error("threshold", "must be between 0 and 1 (a fraction of the largest neighbour count)");
        }
        sd.checkNoUnknownKeys();
    }

    // Free-surface velocity correction.
    s.freeSurfaceCorrection.enabled =
        modelType(d, "freeSurfaceVelocityCorrection", {"ozbulut", "none"}, paper ? "ozbulut" : "none") != "none";
    if (d.found("freeSurfaceVelocityCorrection"))
    {
        const Dictionary& sd = d.subDict("freeSurfaceVelocityCorrection");
        if (s.freeSurfaceCorrection.enabled)
        {
            s.freeSurfaceCorrection.epsilon = sd.getOrDefault<double>("epsilon", 0.075);
            s.freeSurfaceCorrection.units =
                sd.getWordOrDefault("epsilonUnits", {"dxInMetres", "dimensionless"}, "dxInMetres") == "dxInMetres"
                    ? EpsilonUnits::dxInMetres
                    : EpsilonUnits::dimensionless;
            if (!(s.freeSurfaceCorrection.epsilon >= 0 && s.freeSurfaceCorrection.epsilon <= 1))
                sd.error("epsilon", "must be between 0 and 1");
        }
        sd.checkNoUnknownKeys();
    }
    if (s.freeSurfaceCorrection.enabled && !s.freeSurface.detect)
        d.error("freeSurfaceVelocityCorrection",
                "the free-surface velocity correction needs free-surface detection: add "
                "freeSurface { type neighbourCount; } to " + d.fileName() + ", or set this correction to type none");

    // Shifting.
    s.shifting = selectModel(d, "shifting", shiftings(), paper ? "xu" : "none");
    if (s.shifting.enabled && !s.shifting.shiftFreeSurface && !s.freeSurface.detect)
        d.error("shifting", "shifting that spares the free surface needs free-surface detection: add "
                            "freeSurface { type neighbourCount; }, or set shiftFreeSurface yes");

    // The dynamic wall's density clamp: the paper's (and DualSPHysics') yes in the paper
    // preset; no in the default, so that a decelerating flap holds its water
    // (docs/validation.md, the ablation).
    const auto presetClamp = [paper](std::shared_ptr<const WallTreatment> w, const Dictionary& sd) {
        if (w->typeName() == "dynamic" && !sd.found("clampDensity"))
            w = std::make_shared<const DynamicWall>(paper);
        return w;
    };
    // A treatment of the moving bodies' own (wallsAndBodies.H), read first so that the
    // walls' entry knows the keyword.
    const Dictionary& walls = d.subDictOrEmpty("wallTreatment");
    std::shared_ptr<const WallTreatment> bodies;
    if (walls.found("bodies"))
        bodies = presetClamp(selectModel(walls, "bodies", wallTreatments(), "dynamic"), walls.subDict("bodies"));
    s.wallTreatment = presetClamp(selectModel(d, "wallTreatment", wallTreatments(), "dynamic"), walls);
    if (bodies) s.wallTreatment = std::make_shared<const WallsAndBodies>(s.wallTreatment, bodies);
    s.timeIntegration =
        selectModel(d, "timeIntegration", timeIntegrators(), paper ? "predictorCorrector" : "symplectic");

    // The Shepard filter on the state (densityReinitialisation { type shepard; interval 30; }).
    s.densityReinitialisation.enabled = modelType(d, "densityReinitialisation", {"shepard", "none"}, "none") != "none";
    if (d.found("densityReinitialisation"))
    {
        const Dictionary& sd = d.subDict("densityReinitialisation");
        if (s.densityReinitialisation.enabled)
        {
            s.densityReinitialisation.interval = sd.getOrDefault<int>("interval", 30);
            if (!(s.densityReinitialisation.interval >= 1)) sd.error("interval", "must be at least 1 (steps)");
        }
        sd.checkNoUnknownKeys();
    }

    // Sound speed and time step. The paper: c0 = 40 x the wave celerity, the time step from
    // c0 + celerity. The default: c0 = 10 sqrt(g d) (the classic weakly compressible ratio,
    // the largest flow speed of a wave tank being of the order of the shallow-water
    // celerity; the hydrostatic compression rho g d / (rho c0^2) is then 1 %), the time step
    // from c0 + the largest speed: the same waves at the gauge in 62 % of the steps
    // (docs/validation.md, the sound speed's section).
    // The preset picks the reference; the coefficient follows it unless given (one rule for
    // both, an absent entry reading as an empty one).
    {
        const Dictionary& sd = d.subDictOrEmpty("soundSpeed");
        s.soundSpeed.reference = sd.getWordOrDefault("reference", {"waterDepth", "waveCelerity", "flowSpeed"},
                                                     paper ? "waveCelerity" : "waterDepth");
        s.soundSpeed.coefficient =
            sd.getOrDefault<double>("coefficient", s.soundSpeed.reference == "waveCelerity" ? 40.0 : 10.0);
        if (s.soundSpeed.reference == "flowSpeed")
        {
            s.soundSpeed.speed = sd.get<double>("speed");
            if (!(s.soundSpeed.speed > 0)) sd.error("speed", "must be positive");
        }
        if (!(s.soundSpeed.coefficient > 0)) sd.error("coefficient", "must be positive");
        if (d.found("soundSpeed")) sd.checkNoUnknownKeys();
    }
    // The time step's velocity follows the sound speed's reference unless timeStep names it.
    s.timeStep.velocity = s.soundSpeed.reference == "waveCelerity" ? "waveCelerity" : "maxSpeed";
    if (d.found("timeStep"))
    {
        const Dictionary& sd = d.subDict("timeStep");
        s.timeStep.CFL = sd.getOrDefault<double>("CFL", 0.4);
        s.timeStep.velocity = sd.getWordOrDefault("velocity", {"waveCelerity", "maxSpeed"}, s.timeStep.velocity);
        if (!(s.timeStep.CFL > 0 && s.timeStep.CFL <= 1)) sd.error("CFL", "must be in (0, 1]");
        sd.checkNoUnknownKeys();
    }

    if (d.found("checks"))
    {
        const Dictionary& sd = d.subDict("checks");
        const auto range = sd.getOrDefault<std::array<double, 2>>("densityRange", {0.8, 1.2});
        s.densityMin = range[0];
        s.densityMax = range[1];
        if (!(s.densityMin > 0 && s.densityMin < 1 && s.densityMax > 1))
            sd.error("densityRange", "expected (min max) with 0 < min < 1 < max, as fractions of rho0");
        sd.checkNoUnknownKeys();
    }
    if (d.found("neighbourList"))
    {
        const Dictionary& sd = d.subDict("neighbourList");
        const std::string cache = sd.getWordOrDefault("cacheGradientFactors",
                                                      {"auto", "yes", "no", "on", "off", "true", "false"}, "auto");
        s.gradientFactorsAuto = cache == "auto";
        if (cache == "yes" || cache == "on" || cache == "true") s.gradientFactors = CachedGradientFactors{};
        if (cache == "no" || cache == "off" || cache == "false") s.gradientFactors = ComputedGradientFactors{};
        sd.checkNoUnknownKeys();
    }
    d.checkNoUnknownKeys();
    return s;
}

std::string SphSchemes::summary() const
{
    std::ostringstream os;
    os << "    preset                        " << preset << "\n"
       << "    kernel                        " << kernelName << ", h = " << smoothingLengthRatio << " dx\n"
       << "    massRule                      " << (massRule == MassRule::constant ? "constant" : "numberDensity") << "\n"
       << "    kernelGradientCorrection      "
       << std::visit(
              [](auto c) {
                  std::string d = c.typeName;
                  if constexpr (decltype(c)::enabled)
                      d += ", from " + std::to_string(c.fullSupportFraction) + " (blend " +
                           std::to_string(c.blendFraction) + ") of " +
                           (c.momentsMeasure ? "tr(M)/2" : "the largest neighbour count");
                  if constexpr (requires { decltype(c)::highPass; })
                      if constexpr (decltype(c)::highPass)
                      {
                          d += ", its running mean over ";
                          if (c.meanPeriods > 0) d += shortNumber(c.meanPeriods) + " wave period(s)";
                          if (c.meanPeriods > 0 && c.meanTime > 0) d += " (" + shortNumber(c.meanTime) + " s)";
                          if (!(c.meanPeriods > 0)) d += shortNumber(c.meanTime) + " s";
                          d += " taken out";
                          if (c.presetChoice && !(c.meanTime > 0)) d += " (none without a wavemaker)";
                      }
                  return d;
              },
              gradientCorrection)
       << "\n"
       << "    viscosity                     " << viscosityName;
    if (viscosityName == "artificial" || viscosityName == "laminarArtificial") os << ", alpha " << artificialAlpha;
    if (viscosityName == "laminarWallArtificial") os << ", alpha " << artificialAlpha << " on fluid-wall pairs";
    os << "\n    densityFilter                 "
       << std::visit([](auto c) { return std::string(c.typeName); }, densityFilter) << "\n"
       << "    densityDiffusion              "
       << std::visit([](auto c) { return std::string(c.typeName); }, densityDiffusion) << "\n"
       << "    freeSurface                   "
       << (freeSurface.detect ? "neighbourCount, threshold " + std::to_string(freeSurface.threshold) : "none") << "\n"
       << "    freeSurfaceVelocityCorrection ";
    if (freeSurfaceCorrection.enabled)
        os << "ozbulut, epsilon " << freeSurfaceCorrection.epsilon
           << (freeSurfaceCorrection.units == EpsilonUnits::dxInMetres ? " dx[m]" : " (dimensionless)");
    else
        os << "none";
    os << "\n    shifting                      ";
    if (shifting.enabled)
        os << shifting.type << ", coefficient " << shifting.coefficient
           << (shifting.type == "xu" && shifting.shiftFreeSurface ? ", free surface too" : "")
           << (shifting.type == "deltaPlus" ? (shifting.taylorCorrection ? ", Taylor-corrected u, w, rho"
                                                                          : ", no Taylor correction")
                                            : "");
    else
        os << "none";
    os << "\n    wallTreatment                 " << wallTreatment->describe()
       << "\n    timeIntegration               " << timeIntegration->typeName()
       << "\n    densityReinitialisation       "
       << (densityReinitialisation.enabled ? "shepard, every " + std::to_string(densityReinitialisation.interval) + " steps"
                                           : std::string("none"))
       << "\n    soundSpeed                    " << soundSpeed.coefficient << " x " << soundSpeed.reference
       << "\n    timeStep                      CFL " << timeStep.CFL << " with c0 + " << timeStep.velocity
       << "\n    gradient factors              "
       << std::visit([](auto c) { return std::string(c.typeName); }, gradientFactors)
       << (gradientFactorsAuto ? " (auto: cached up to " + std::to_string(autoCacheParticles) + " particles)" : "")
       << "\n";
    return os.str();
}

void SphSchemes::chooseFor(std::size_t particles)
{
    if (!gradientFactorsAuto) return;
    if (particles <= autoCacheParticles) gradientFactors = CachedGradientFactors{};
    else gradientFactors = ComputedGradientFactors{};
}

KernelChoice makeKernel(const SphSchemes& s, double h) { return kernels().make(s.kernelName, h); }

ViscosityChoice makeViscosity(const SphSchemes& s, double h, double nu, double c0)
{
    return viscosities().make(s.viscosityName, ViscosityParameters{s.artificialAlpha, h, nu, c0});
}

} // namespace swf
