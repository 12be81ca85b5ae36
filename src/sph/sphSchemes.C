#include "sphSchemes.H"

#include <sstream>

namespace swf {

namespace {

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

} // namespace

SphSchemes SphSchemes::read(const Dictionary& d)
{
    SphSchemes s;
    s.preset = d.getWordOrDefault("preset", {"default", "paper"}, "default");
    const bool paper = s.preset == "paper";
    if (paper) s.massRule = MassRule::numberDensity;

    s.kernelName = d.getWordOrDefault("kernel", {"quintic", "wendlandC2"}, paper ? "quintic" : "wendlandC2");
    s.smoothingLengthRatio = d.getOrDefault<double>("smoothingLengthRatio", paper ? 1.33 : 2.0);
    if (!(s.smoothingLengthRatio >= 0.8 && s.smoothingLengthRatio <= 3))
        d.error("smoothingLengthRatio", "h/dx must be between 0.8 and 3");

    const std::string mass = d.getWordOrDefault("massRule", {"constant", "numberDensity"},
                                                paper ? "numberDensity" : "constant");
    s.massRule = mass == "constant" ? MassRule::constant : MassRule::numberDensity;

    // Kernel gradient correction.
    if (modelType(d, "kernelGradientCorrection", {"bonetLok", "none"}, paper ? "bonetLok" : "none") == "none")
        s.gradientCorrection = NoKernelGradientCorrection{};
    else
    {
        BonetLokCorrection c;
        if (d.found("kernelGradientCorrection"))
        {
            const Dictionary& sd = d.subDict("kernelGradientCorrection");
            c.minDeterminant = sd.getOrDefault<double>("minDeterminant", 0.1);
            c.fullSupportFraction = sd.getOrDefault<double>("fullSupportFraction", 0.65);
            sd.checkNoUnknownKeys();
        }
        s.gradientCorrection = c;
    }

    // Viscosity.
    s.viscosityName = modelType(d, "viscosity", {"laminar", "artificial", "laminarArtificial", "none"}, "laminar");
    if (d.found("viscosity"))
    {
        const Dictionary& sd = d.subDict("viscosity");
        if (s.viscosityName == "artificial" || s.viscosityName == "laminarArtificial")
        {
            s.artificialAlpha = sd.get<double>("alpha");
            if (!(s.artificialAlpha > 0)) sd.error("alpha", "must be positive");
        }
        sd.checkNoUnknownKeys();
    }

    // Density filter.
    if (modelType(d, "densityFilter", {"shepard", "none"}, paper ? "shepard" : "none") == "none")
        s.densityFilter = NoDensityFilter{};
    if (d.found("densityFilter")) d.subDict("densityFilter").checkNoUnknownKeys();

    // Density diffusion (not in the paper).
    if (modelType(d, "densityDiffusion", {"none", "fourtakas"}, paper ? "none" : "fourtakas") == "fourtakas")
    {
        FourtakasDensityDiffusion dd;
        const Dictionary& sd = d.subDictOrEmpty("densityDiffusion");
        dd.delta = sd.getOrDefault<double>("delta", 0.1);
        if (!(dd.delta > 0 && dd.delta <= 1)) sd.error("delta", "must be in (0, 1]; 0.1 is usual");
        s.densityDiffusion = dd;
    }
    if (d.found("densityDiffusion")) d.subDict("densityDiffusion").checkNoUnknownKeys();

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
    s.shifting.enabled = modelType(d, "shifting", {"xu", "none"}, paper ? "xu" : "none") != "none";
    if (d.found("shifting"))
    {
        const Dictionary& sd = d.subDict("shifting");
        if (s.shifting.enabled)
        {
            s.shifting.coefficient = sd.getOrDefault<double>("coefficient", 0.04);
            s.shifting.shiftFreeSurface = sd.getOrDefault<bool>("shiftFreeSurface", false);
            s.shifting.fullSupportFraction = sd.getOrDefault<double>("fullSupportFraction", 0.65);
            if (!(s.shifting.coefficient > 0 && s.shifting.coefficient <= 0.5))
                sd.error("coefficient", "must be between 0 and 0.5 (typical 0.01-0.1)");
        }
        sd.checkNoUnknownKeys();
    }
    if (s.shifting.enabled && !s.shifting.shiftFreeSurface && !s.freeSurface.detect)
        d.error("shifting", "shifting that spares the free surface needs free-surface detection: add "
                            "freeSurface { type neighbourCount; }, or set shiftFreeSurface yes");

    // Walls.
    s.wallTreatment = modelType(d, "wallTreatment", {"dynamic", "adami"}, "dynamic") == "adami"
                          ? WallTreatment::adami
                          : WallTreatment::dynamic;
    if (d.found("wallTreatment")) d.subDict("wallTreatment").checkNoUnknownKeys();

    // Sound speed and time step.
    if (d.found("soundSpeed"))
    {
        const Dictionary& sd = d.subDict("soundSpeed");
        s.soundSpeed.reference = sd.getWordOrDefault("reference", {"waveCelerity", "flowSpeed"}, "waveCelerity");
        s.soundSpeed.coefficient =
            sd.getOrDefault<double>("coefficient", s.soundSpeed.reference == "waveCelerity" ? 40.0 : 10.0);
        if (s.soundSpeed.reference == "flowSpeed")
        {
            s.soundSpeed.speed = sd.get<double>("speed");
            if (!(s.soundSpeed.speed > 0)) sd.error("speed", "must be positive");
        }
        if (!(s.soundSpeed.coefficient > 0)) sd.error("coefficient", "must be positive");
        sd.checkNoUnknownKeys();
    }
    if (d.found("timeStep"))
    {
        const Dictionary& sd = d.subDict("timeStep");
        s.timeStep.CFL = sd.getOrDefault<double>("CFL", 0.4);
        s.timeStep.velocity = sd.getWordOrDefault("velocity", {"waveCelerity", "maxSpeed"},
                                                  s.soundSpeed.reference == "waveCelerity" ? "waveCelerity" : "maxSpeed");
        if (!(s.timeStep.CFL > 0 && s.timeStep.CFL <= 1)) sd.error("CFL", "must be in (0, 1]");
        sd.checkNoUnknownKeys();
    }
    else if (s.soundSpeed.reference != "waveCelerity")
        s.timeStep.velocity = "maxSpeed";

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
       << std::visit([](auto c) { return std::string(c.typeName); }, gradientCorrection) << "\n"
       << "    viscosity                     " << viscosityName;
    if (viscosityName == "artificial" || viscosityName == "laminarArtificial") os << ", alpha " << artificialAlpha;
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
        os << "xu, coefficient " << shifting.coefficient << (shifting.shiftFreeSurface ? ", free surface too" : "");
    else
        os << "none";
    os << "\n    wallTreatment                 " << (wallTreatment == WallTreatment::dynamic ? "dynamic" : "adami")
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

KernelChoice makeKernel(const SphSchemes& s, double h)
{
    if (s.kernelName == "wendlandC2") return WendlandC2Kernel(h);
    return QuinticKernel(h);
}

ViscosityChoice makeViscosity(const SphSchemes& s, double h, double nu)
{
    const double eta2 = 0.01 * h * h;
    LaminarViscosity laminar{nu, eta2};
    ArtificialViscosity artificial{s.artificialAlpha, h, eta2};
    if (s.viscosityName == "none") return NoViscosity{};
    if (s.viscosityName == "artificial") return artificial;
    if (s.viscosityName == "laminarArtificial") return LaminarArtificialViscosity{laminar, artificial};
    return laminar;
}

} // namespace swf
