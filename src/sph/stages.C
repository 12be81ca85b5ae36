#include "stage.H"

#include "stages/dampingZone.H"
#include "stages/uniformBodyForce.H"

namespace swf {

const char* hookName(StageHook hook)
{
    switch (hook)
    {
        case StageHook::beforeStep: return "beforeStep";
        case StageHook::afterForces: return "afterForces";
        case StageHook::afterCorrector: return "afterCorrector";
        case StageHook::afterStep: return "afterStep";
    }
    return "?";
}

StageRegistry& stageRegistry()
{
    // One line per stage type of constant/sphModels.
    static StageRegistry r = [] {
        StageRegistry reg("constant/sphModels type");
        reg.add("uniformBodyForce", [](const std::string& name, const Dictionary& d, const SphSolver&) {
            return std::unique_ptr<Stage>(std::make_unique<UniformBodyForce>(name, d));
        }, "a body force per unit mass on the fluid (afterForces)");
        reg.add("dampingZone", [](const std::string& name, const Dictionary& d, const SphSolver&) {
            return std::unique_ptr<Stage>(std::make_unique<DampingZone>(name, DampingZoneParameters::read(d)));
        }, "relaxes the fluid's velocity to zero over a length (afterCorrector; Altomare et al. 2017)");
        return reg;
    }();
    return r;
}

} // namespace swf
