#pragma once
// The function objects of controlDict's functions { } dictionary.

#include <memory>
#include <vector>

#include "functionObject.H"

namespace swf {

class FunctionObjectList
{
public:
    // Builds every entry of `functions` (an absent dictionary gives an empty list);
    // an unknown type lists the valid ones.
    FunctionObjectList(const Dictionary& controlDict, const RunTime& runTime, const SphSolver& solver);

    void execute(const SphSolver& solver, const RunTime& runTime);
    void end();
    std::size_t size() const { return objects_.size(); }

    static std::vector<std::string> types();

private:
    std::vector<std::unique_ptr<FunctionObject>> objects_;
};

} // namespace swf
