#pragma once
// Run-time function objects, as OpenFOAM's: entries of controlDict's
//
//   functions
//   {
//       <name> { type <type>; ... }
//   }
//
// each built by type name (functionObjectList.C holds the registry), executed after
// every time step with read-only access to the solver, and told when the run ends.
// Output goes to postProcessing/<name>/<startTime>/.

#include <filesystem>
#include <string>

#include "dictionary.H"
#include "runTime.H"
#include "sphSolver.H"

namespace swf {

class FunctionObject
{
public:
    FunctionObject(std::string name, const RunTime& runTime)
        : name_(std::move(name)),
          outputDir_(runTime.caseDir() / "postProcessing" / name_ / runTime.startTimeName()) {}
    virtual ~FunctionObject() = default;

    const std::string& name() const { return name_; }
    const std::filesystem::path& outputDir() const { return outputDir_; }

    virtual void execute(const SphSolver& solver, const RunTime& runTime) = 0;
    virtual void end() {}

private:
    std::string name_;
    std::filesystem::path outputDir_;
};

} // namespace swf
