#include "argList.H"

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include <unistd.h>

#include "error.H"
#include "threading.H"

namespace swf {

namespace po = boost::program_options;
namespace fs = std::filesystem;

ArgList::ArgList(std::string executable, std::string synopsis)
    : executable_(std::move(executable)), synopsis_(std::move(synopsis)), options_("Options")
{
    options_.add_options()
        ("case", po::value<std::string>()->value_name("dir"),
         "Case directory (default: the current directory)")
        ("threads", po::value<int>()->value_name("N"),
         "OpenMP threads (default: OMP_NUM_THREADS, else one per core, which sphWaveFoam lowers while another "
         "process keeps a core busy); wins over OMP_NUM_THREADS. "
         "Threads sleep at barriers (OMP_WAIT_POLICY=passive) unless OMP_WAIT_POLICY or GOMP_SPINCOUNT is set")
        ("help", "Print this usage and exit");
}

ArgList& ArgList::withTimeSelection()
{
    if (timeOptions_) return *this;
    timeOptions_ = true;
    options_.add_options()
        ("time", po::value<std::string>()->value_name("ranges"),
         "Times to process: comma-separated values and inclusive ranges, e.g. '0:1,1.5,2:' "
         "(':B' up to B, 'A:' from A on)")
        ("latestTime", "Process the latest time only (added to any -time selection)")
        ("noZero", "Exclude the 0 folder from the selection");
    return *this;
}

po::options_description_easy_init ArgList::addOptions()
{
    return options_.add_options();
}

ArgList& ArgList::addPositional(const std::string& name, const std::string& description, int maxCount)
{
    positional_.add(name.c_str(), maxCount);
    positionalHelp_.emplace_back(name, description);
    return *this;
}

std::vector<std::string> ArgList::positional(const std::string& name) const
{
    if (!vm_.count(name)) return {};
    return vm_[name].as<std::vector<std::string>>();
}

void ArgList::printUsage(std::ostream& os, bool full) const
{
    // "<name>" once per name; "<name>..." when it takes several values.
    const unsigned total = positional_.max_total_count();
    const bool unlimited = total == std::numeric_limits<unsigned>::max();
    std::string positionals;
    for (std::size_t k = 0; k < positionalHelp_.size(); ++k)
    {
        const std::string& name = positionalHelp_[k].first;
        unsigned count = 0;
        for (unsigned i = 0; i < std::min(total, 1000u); ++i)
            if (positional_.name_for_position(i) == name) ++count;
        const bool many = count > 1 || (unlimited && k + 1 == positionalHelp_.size());
        positionals += " <" + name + ">" + (many ? "..." : "");
    }
    os << "Usage: " << executable_ << " [OPTIONS]" << positionals << "\n";
    if (!full) return;

    if (!synopsis_.empty()) os << "\n" << synopsis_ << "\n";

    std::vector<std::pair<std::string, std::string>> rows;
    for (const auto& [name, description] : positionalHelp_) rows.emplace_back("<" + name + ">", description);
    const std::size_t nPositional = rows.size();
    for (const auto& opt : options_.options())
    {
        std::string left = "-" + opt->long_name();
        std::string description = opt->description();
        if (opt->semantic()->max_tokens() > 0)
        {
            // Boost gives "arg (=0.5)": the value's name, then any default.
            const std::string parameter = opt->format_parameter();
            const std::size_t d = parameter.find(" (=");
            left += " <" + parameter.substr(0, d) + ">";
            if (d != std::string::npos && parameter.back() == ')')
                description += " (default: " + parameter.substr(d + 3, parameter.size() - d - 4) + ")";
        }
        rows.emplace_back(left, description);
    }
    std::size_t width = 0;
    for (const auto& r : rows) width = std::max(width, r.first.size());

    for (std::size_t i = 0; i < rows.size(); ++i)
    {
        if (i == 0 && nPositional > 0) os << "\nArguments:\n";
        if (i == nPositional) os << "\nOptions:\n";
        os << "  " << std::left << std::setw(int(width)) << rows[i].first << "  " << rows[i].second << "\n";
    }
    os << "\nOptions take a single or double dash: -case DIR and --case DIR are the same.\n";
}

void ArgList::parse(int argc, char** argv)
{
    commandLine_ = executable_;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        const bool quote = a.empty() || a.find_first_of(" \t'\"*?") != std::string::npos;
        commandLine_ += " " + (quote ? "'" + a + "'" : a);
    }

    // Positional names are options to Boost, hidden from the usage and from the user.
    po::options_description hidden;
    for (const auto& [name, description] : positionalHelp_)
        hidden.add_options()(name.c_str(), po::value<std::vector<std::string>>(), description.c_str());
    po::options_description all;
    all.add(options_).add(hidden);

    auto fail = [&](const std::string& message) {
        std::cerr << executable_ << ": " << message << "\n";
        printUsage(std::cerr, false);
        std::cerr << "Run '" << executable_ << " -help' for the options.\n";
        std::exit(1);
    };

    // Our own scan first, for a message with the option as typed and the nearest
    // valid one (Boost would report "-l" for "-lateTime", taking it as a short option).
    std::vector<std::string> known;
    for (const auto& opt : options_.options()) known.push_back(opt->long_name());
    for (int i = 1; i < argc; ++i)
    {
        const std::string tok = argv[i];
        if (tok == "--") break;
        if (tok.size() < 2 || tok[0] != '-') continue;
        if (std::isdigit(static_cast<unsigned char>(tok[1])) || tok[1] == '.') continue;   // -1.5
        std::string name = tok.substr(tok[1] == '-' ? 2 : 1);
        const bool inlineValue = name.find('=') != std::string::npos;
        name = name.substr(0, name.find('='));
        const po::option_description* d = options_.find_nothrow(name, false, false, false);
        if (!d)
        {
            const std::string near = nearestWord(name, known);
            fail("unknown option '" + tok.substr(0, tok.find('=')) + "'"
                 + (near.empty() ? std::string() : "; did you mean '-" + near + "'?"));
            continue;   // not reached: fail() exits
        }
        if (d->semantic()->max_tokens() > 0 && !inlineValue) ++i;   // its value
    }

    namespace cls = po::command_line_style;
    const int style = (cls::default_style | cls::allow_long_disguise) & ~cls::allow_guessing;
    try
    {
        po::store(po::command_line_parser(argc, argv).options(all).positional(positional_).style(style).run(),
                  vm_);
        if (vm_.count("help"))
        {
            printUsage(std::cout, true);
            std::cout.flush();
            std::exit(0);
        }
        po::notify(vm_);
    }
    catch (const po::error& e)
    {
        // Boost names options "--depth"; the convention here is "-depth".
        std::string message = e.what();
        for (std::size_t at; (at = message.find("'--")) != std::string::npos;) message.erase(at + 1, 1);
        fail(message);
    }

    if (vm_.count("threads"))
    {
        const int n = vm_["threads"].as<int>();
        if (n < 1) fail("-threads needs a positive number of threads, not " + std::to_string(n));
        setThreads(n);
    }

    if (vm_.count("case")) caseDir_ = vm_["case"].as<std::string>();
    std::error_code ec;
    if (!fs::is_directory(caseDir_, ec))
    {
        std::cerr << executable_ << ": cannot open case directory '" << caseDir_.string() << "'\n";
        std::exit(1);
    }

    if (timeOptions_)
    {
        timeSelection_.ranges = vm_.count("time") ? vm_["time"].as<std::string>() : std::string();
        timeSelection_.latestTime = vm_.count("latestTime") > 0;
        timeSelection_.noZero = vm_.count("noZero") > 0;
        // Check the -time syntax now, so a typo stops the run before any work.
        if (!timeSelection_.ranges.empty())
        {
            try
            {
                timeSelection_.select({});
            }
            catch (const FatalError& e)
            {
                fail(e.what());
            }
        }
    }
}

void ArgList::printBanner(std::ostream& os) const
{
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm local{};
    localtime_r(&now, &local);
    char date[64], hms[64];
    std::strftime(date, sizeof date, "%b %d %Y", &local);
    std::strftime(hms, sizeof hms, "%H:%M:%S", &local);

    char host[256] = "unknown";
    if (::gethostname(host, sizeof host) != 0) std::snprintf(host, sizeof host, "unknown");
    host[sizeof host - 1] = '\0';

    std::error_code ec;
    fs::path casePath = fs::weakly_canonical(fs::absolute(caseDir_, ec), ec);
    if (casePath.empty()) casePath = caseDir_;

    const std::string rule = "/*---------------------------------------------------------------------------*\\";
    os << rule << "\n"
       << "  sphWaveFoam: SPH numerical wave tank" << "\n"
       << "  Application : " << executable_ << "\n"
       << "\\*---------------------------------------------------------------------------*/\n"
       << "Exec   : " << (commandLine_.empty() ? executable_ : commandLine_) << "\n"
       << "Date   : " << date << "\n"
       << "Time   : " << hms << "\n"
       << "Host   : " << host << "\n"
       << "PID    : " << long(::getpid()) << "\n"
       << "Case   : " << casePath.string() << "\n"
       << "nThreads : " << threadSummary() << "\n"
       << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n"
       << std::endl;
}

} // namespace swf
