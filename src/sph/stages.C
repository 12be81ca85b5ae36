#include "stage.H"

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
        return reg;
    }();
    return r;
}

} // namespace swf
