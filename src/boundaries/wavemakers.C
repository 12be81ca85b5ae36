#include "wavemakers.H"

#include "flapWavemaker.H"
#include "pistonWavemaker.H"

namespace swf {

const WavemakerRegistry& wavemakers()
{
    static const WavemakerRegistry registry = [] {
        WavemakerRegistry r("wavemaker type");
        r.add("flap", [](const ParticleSet& p, const Dictionary& d, double g) { return std::make_unique<FlapWavemaker>(p, d, g); },
              "a paddle hinged at any height");
        r.add("piston", [](const ParticleSet& p, const Dictionary& d, double g) { return std::make_unique<PistonWavemaker>(p, d, g); },
              "a paddle translating as a whole");
        return r;
    }();
    return registry;
}

std::filesystem::path targetSpectrumFile(const std::filesystem::path& waveProperties)
{
    namespace fs = std::filesystem;
    if (waveProperties.filename() != "waveProperties" || waveProperties.parent_path().filename() != "constant" ||
        !fs::is_regular_file(waveProperties))
        return {};
    return waveProperties.parent_path().parent_path() / "postProcessing" / "waveModel" / "targetSpectrum.dat";
}

std::unique_ptr<BodyMotion> makeWavemaker(const ParticleSet& particles, const Dictionary& dict, double g)
{
    std::unique_ptr<Wavemaker> w = wavemakers().select(dict, "type", "", particles, dict, g);
    const auto file = targetSpectrumFile(dict.fileName());
    if (!file.empty() && !w->waveModel().targetSpectrum().empty())
    {
        std::filesystem::create_directories(file.parent_path());
        writeTargetSpectrum(w->waveModel(), file.string());
    }
    return w;
}

} // namespace swf
