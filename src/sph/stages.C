#include "stage.H"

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
        return reg;
    }();
    return r;
}

} // namespace swf
