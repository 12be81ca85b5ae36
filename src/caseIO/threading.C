#include "threading.H"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace swf {

namespace {

bool threadsOption = false;         // -threads was given
std::string application;            // argv[0]'s name, for "default of sphWaveFoam"
std::string restartFailure;         // why the restart did not happen, if it failed

std::string environment(const char* name)
{
    const char* v = std::getenv(name);
    return v ? std::string(v) : std::string();
}

std::string marker() { return std::string(waitPolicyVariable) + "=" + waitPolicyDefault; }

// The variable holds the value the restart put there (not the user's).
bool setByDefaults(const char* name)
{
    return name == std::string(waitPolicyVariable) && environment(name) == waitPolicyDefault
           && environment(threadDefaultsMarker) == marker();
}

// The two variables of libgomp's waiting; empty counts as unset.
constexpr const char* waitVariables[] = {"OMP_WAIT_POLICY", "GOMP_SPINCOUNT"};

// The user set a wait policy: a variable of the two is set, and not by the restart.
bool userWaitPolicy()
{
    for (const char* name : waitVariables)
        if (!environment(name).empty() && !setByDefaults(name)) return true;
    return false;
}

std::string baseName(const char* path)
{
    std::string s = path ? path : "";
    const std::size_t slash = s.rfind('/');
    return slash == std::string::npos ? s : s.substr(slash + 1);
}

} // namespace

int threadCount()
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

void useThreads(int n)
{
#ifdef _OPENMP
    omp_set_num_threads(n);
#endif
    (void)n;
}

void setThreads(int n)
{
    useThreads(n);
    threadsOption = true;
}

bool threadCountFixed() { return threadsOption || !environment("OMP_NUM_THREADS").empty(); }

void applyThreadDefaults(char** argv)
{
    application = baseName(argv && argv[0] ? argv[0] : "");
#ifdef _OPENMP
    if (threadCount() < 2 || userWaitPolicy()) return;
    if (std::getenv(threadDefaultsMarker)) return;   // restarted already: never loop
    if (::setenv(waitPolicyVariable, waitPolicyDefault, 1) != 0
        || ::setenv(threadDefaultsMarker, marker().c_str(), 1) != 0)
    {
        restartFailure = std::strerror(errno);
        return;
    }
    std::cout.flush();
    std::cerr.flush();
    ::execv("/proc/self/exe", argv);
    // Still here: the runtime keeps the policy it read at start; say so in the log.
    restartFailure = std::string("/proc/self/exe: ") + std::strerror(errno);
    ::unsetenv(waitPolicyVariable);
    ::unsetenv(threadDefaultsMarker);
#endif
}

std::string threadSummary()
{
    const int n = threadCount();
    std::string s = std::to_string(n);
#ifndef _OPENMP
    return s + " (OpenMP not compiled in)";
#else
    if (threadsOption) s += " (-threads)";
    else if (!environment("OMP_NUM_THREADS").empty()) s += " (OMP_NUM_THREADS)";
    else s += " (one per core; -threads or OMP_NUM_THREADS to change)";

    std::string policy;
    for (const char* name : waitVariables)
    {
        const std::string value = environment(name);
        if (value.empty()) continue;
        policy += policy.empty() ? ", wait policy " : ", ";
        policy += name == std::string("GOMP_SPINCOUNT") ? "spin count " + value : value;
        if (!setByDefaults(name)) policy += " (" + std::string(name) + ")";
        else
            policy += " (default of " + (application.empty() ? std::string("the applications") : application)
                      + "; set OMP_WAIT_POLICY to change)";
    }
    if (!policy.empty()) s += policy;
    else if (n < 2)
        s += ", no wait policy needed on one thread";
    else
    {
        s += ", wait policy: the OpenMP runtime's default (threads spin before they sleep)";
        if (!restartFailure.empty())
            s += "; the restart with " + marker() + " failed (" + restartFailure + "): set it in the environment";
    }
    return s;
#endif
}

} // namespace swf
