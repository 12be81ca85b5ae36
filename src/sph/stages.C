#include "stage.H"

#include "dampingZone.H"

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
        reg.add("dampingZone", [](const std::string& name, const Dictionary& d, const SphSolver&) -> std::unique_ptr<Stage> {
            return std::make_unique<DampingZone>(name, DampingZoneParameters::read(d)); }, "relaxes the velocity to zero over a length (Altomare et al. 2017)");
        return reg;
    }();
    return r;
}

} // namespace swf
