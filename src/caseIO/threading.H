#pragma once
// OpenMP threads and wait policy of the applications, chosen so that a run holds up
// on a machine where another process keeps a core busy.
//
// Threads: the -threads option (ArgList) wins over OMP_NUM_THREADS, which wins over
// the OpenMP runtime's default (one thread per core the process may run on).
//
// Wait policy: with the runtime's default, GCC's OpenMP threads spin for 300,000
// iterations (a few milliseconds) at every barrier before they sleep. When another
// process holds one of the cores, the spinning thread takes the time slice that its
// late partner needs, and a 2-thread run gets several times slower than one thread.
// The applications therefore run with OMP_WAIT_POLICY=passive unless the user set
// OMP_WAIT_POLICY or GOMP_SPINCOUNT (the user's setting always wins). libgomp reads
// these variables once, when it is loaded before main, so setting them later has no
// effect: applyThreadDefaults() sets the variable and re-executes the program once,
// with the same arguments and the same PID. SWF_THREAD_DEFAULTS (the variables set,
// e.g. "OMP_WAIT_POLICY=passive") marks the restarted process, so it never loops,
// and tells a child application that the setting is the default and not the user's.
// A run on one thread waits for no one and is not restarted. The restart costs about
// 7 ms of CPU per start. Under valgrind, set OMP_WAIT_POLICY: a restarted program
// would run outside the tool.
//
//   int main(int argc, char** argv)
//   {
//       ArgList args("sphWaveFoam", "...");
//       args.parse(argc, argv);
//       applyThreadDefaults(argv);         // first, before any output or file
//       ...

#include <string>

namespace swf {

// The variable and value the applications set when the user set no wait policy.
inline constexpr const char* waitPolicyVariable = "OMP_WAIT_POLICY";
inline constexpr const char* waitPolicyDefault = "passive";
// Names the variables this process's defaults set (the restart's marker).
inline constexpr const char* threadDefaultsMarker = "SWF_THREAD_DEFAULTS";

// Restarts the program with the default wait policy where the user set none (unset
// or empty) and more than one thread will run. Call it after ArgList::parse (which
// applies -threads) and before anything else. Returns only when no restart is needed
// or when the restart failed (the run then keeps the runtime's policy, and
// threadSummary() says why).
void applyThreadDefaults(char** argv);

// Uses n threads for the parallel regions from now on (the -threads option); n >= 1.
void setThreads(int n);

// The user chose the thread count: -threads, or OMP_NUM_THREADS set (and not empty).
// Otherwise the solver adapts it to the machine's load (adaptiveThreads.H).
bool threadCountFixed();

// Uses n threads from now on, as the solver's adaptation chose (not the user's choice).
void useThreads(int n);

// The thread count and wait policy in effect, and where each came from, e.g.
//   "2 (OMP_NUM_THREADS), wait policy passive (default of the applications; set OMP_WAIT_POLICY to change)"
std::string threadSummary();

// The thread count of the parallel regions (1 without OpenMP).
int threadCount();

} // namespace swf
