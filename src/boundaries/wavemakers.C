#include "wavemakers.H"

#include <functional>
#include <map>

#include "flapWavemaker.H"

namespace swf {

std::unique_ptr<BodyMotion> makeWavemaker(const ParticleSet& particles, const Dictionary& dict, double g)
{
    using Factory = std::function<std::unique_ptr<BodyMotion>(const ParticleSet&, const Dictionary&, double)>;
    static const std::map<std::string, Factory> registry{
        {"flap", [](const ParticleSet& p, const Dictionary& d, double gg) { return std::make_unique<FlapWavemaker>(p, d, gg); }},
    };
    std::vector<std::string> names;
    for (const auto& [name, f] : registry) names.push_back(name);
    const std::string type = dict.getWord("type", names);
    return registry.at(type)(particles, dict, g);
}

} // namespace swf
