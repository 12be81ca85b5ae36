#pragma once
// Command-line conventions shared by every application, in OpenFOAM's style:
//   app [-case DIR] [-time RANGES | -latestTime] [-noZero] [-threads N] [-help] [app options]
// Options are single-dash words (double dash also accepted). Built on
// Boost.Program_options. -help prints the usage and exits 0; an unknown option
// prints the usage with the nearest option and exits 1. -threads N sets the OpenMP
// threads and wins over OMP_NUM_THREADS (threading.H: the wait policy, the restart).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "threading.H"
#include "timeFolders.H"

namespace swf {

class ArgList
{
public:
    ArgList(std::string executable, std::string synopsis);

    // Which standard options this application takes (-case and -help always).
    ArgList& withTimeSelection();     // -time, -latestTime, -noZero (-threads always)
    // Application-specific options, via Boost.Program_options.
    boost::program_options::options_description_easy_init addOptions();
    // Positional arguments (name, description), e.g. "input" for waveEnergy.
    ArgList& addPositional(const std::string& name, const std::string& description, int maxCount = 1);

    // Parses; on -help prints and std::exit(0); on error prints and std::exit(1).
    // Applies -threads N (setThreads) when given.
    void parse(int argc, char** argv);

    const std::filesystem::path& caseDir() const { return caseDir_; }   // default "."
    const TimeSelection& timeSelection() const { return timeSelection_; }
    const boost::program_options::variables_map& options() const { return vm_; }
    bool found(const std::string& option) const { return vm_.count(option) > 0; }
    template<class T> T get(const std::string& option) const { return vm_[option].as<T>(); }
    std::vector<std::string> positional(const std::string& name) const;

    // The header every application prints first (name, case, date, host, threads).
    void printBanner(std::ostream& os) const;

private:
    std::string executable_, synopsis_;
    boost::program_options::options_description options_;
    boost::program_options::positional_options_description positional_;
    std::vector<std::pair<std::string, std::string>> positionalHelp_;
    boost::program_options::variables_map vm_;
    std::filesystem::path caseDir_ = ".";
    TimeSelection timeSelection_;
    bool timeOptions_ = false;
    std::string commandLine_;         // argv joined, for the banner's "Exec" line

    void printUsage(std::ostream& os, bool full) const;
};

} // namespace swf
