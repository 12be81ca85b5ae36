// sphWaveFoam: weakly compressible SPH solver for numerical wave tanks with a flap
// wavemaker (physics.md; Ozbulut, "Modeling of a numerical regular wave generator tank
// by SPH"). The loop below is the paper's section 2.4: a step, the checks, the function
// objects, the writes.
//
//   sphWaveFoam [-case DIR]
//   mpirun -np N sphWaveFoam -parallel [-case DIR]     (docs/parallel.md)
//
// Reads system/controlDict, system/sphSchemes, constant/{transportProperties,g,waveProperties}
// and the start time; writes time folders, the .pvd, and postProcessing/ of the function
// objects. SIGINT/SIGTERM write the current time and stop; a blow-up stops with the step,
// the time, the particle and the reason, keeping the last good time folder.
// With -parallel the tank is cut into slabs along x, one per MPI rank; rank 0 writes
// the log and postProcessing/, every rank its piece of each time folder.

#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>

#include "adaptiveThreads.H"
#include "argList.H"
#include "communicator.H"
#include "functionObjectList.H"
#include "progressLog.H"
#include "sphCase.H"

using namespace swf;

namespace {
volatile std::sig_atomic_t stopSignal = 0;
void requestStop(int sig) { stopSignal = sig; }
} // namespace

int main(int argc, char** argv)
{
    ArgList args("sphWaveFoam", "Weakly compressible SPH wave tank solver with a flap wavemaker");
    args.addOptions()("parallel", "Run in parallel under mpirun: one slab of the tank per MPI rank (docs/parallel.md)");
    args.parse(argc, argv);
    applyThreadDefaults(argv);   // may restart once with OMP_WAIT_POLICY set (threading.H)
    // MPI starts only for -parallel: a serial run needs no mpirun.
    std::unique_ptr<ParallelRun> mpi;
    if (args.found("parallel"))
    {
        if (!Communicator::haveMpi())
        {
            std::cerr << "\n--> sphWaveFoam: -parallel, but this build has no MPI (install libopenmpi-dev "
                         "openmpi-bin and rebuild); run without -parallel\n";
            return 1;
        }
        mpi = std::make_unique<ParallelRun>(argc, argv);
    }
    const Communicator* comm = mpi ? &mpi->world() : nullptr;
    const bool master = !comm || comm->master();
    // The other ranks' output is rank 0's: their standard output is silenced.
    if (!master) std::cout.setstate(std::ios::badbit);
    bool stepping = false;
    try
    {
        args.printBanner(std::cout);
        if (comm) std::cout << "Parallel : " << comm->size() << " MPI ranks x " << threadCount() << " threads\n\n";
        SphCase tank(args.caseDir(), comm);
        RunTime& runTime = *tank.runTime;
        auto solver = tank.makeSolver();
        FunctionObjectList functions(tank.controlDict, runTime, *solver);
        ProgressLog log(std::cout, tank, *solver);
        if (const BlowUp b = solver->check(); b.happened)
        {
            if (master) log.blowUp(b, 0);
            return 2;
        }
        // Threads the user did not fix follow the machine's load (adaptiveThreads.H); a
        // parallel run keeps its ranks x threads.
        const bool adapt = !comm && !threadCountFixed() && threadCount() > 1;
        AdaptiveThreads adaptive(adapt ? threadCount() : 1);
        if (adapt)
            std::cout << "Threads: adapted to the machine's load, 1 to " << threadCount()
                      << " (fixed by -threads N or OMP_NUM_THREADS)\n\n";
        stepping = true;
        std::signal(SIGINT, requestStop);
        std::signal(SIGTERM, requestStop);

        while (runTime.running())
        {
            // One step of the paper's algorithm (SphSolver::step, physics.md sec. 5):
            // neighbour search; kernel sums, free surface, boundary, forces at t^n;
            // predict to t + dt/2 with the wavemaker; the same with the density filter;
            // correct to t + dt; free-surface velocity correction; positions and the
            // wavemaker at t + dt; shifting. The log lists the stages of this case.
            const auto stepStart = std::chrono::steady_clock::now();
            const double dt = solver->step(runTime);
            if (adapt)
            {
                const long changes = adaptive.adoptions();
                if (adaptive.record(std::chrono::duration<double>(std::chrono::steady_clock::now() - stepStart).count()))
                    useThreads(adaptive.threads());
                if (adaptive.adoptions() != changes)
                    std::cout << "Threads: " << adaptive.lastChange() << ", step " << runTime.timeIndex() + 1 << "\n";
            }
            runTime.advance(dt);

            if (const BlowUp b = solver->check(); b.happened)
            {
                if (master) log.blowUp(b, dt);
                return 2;
            }
            functions.execute(*solver, runTime);
            // A signal reaches one rank or all: every rank stops at the same step.
            if (comm) stopSignal = std::sig_atomic_t(comm->max(std::int64_t(stopSignal)));
            if (stopSignal) runTime.requestWrite();
            if (runTime.writeTime()) tank.writeTime(*solver);
            log.step(dt);
            if (stopSignal)
            {
                std::cout << "\nSignal " << stopSignal << ": wrote time " << runTime.timeName()
                          << " and stopped; continue with startFrom latestTime\n";
                break;
            }
        }
        functions.end();
        log.finish();
        if (adapt) std::cout << "Threads: " << adaptive.summary() << "\n";
        return 0;
    }
    catch (const NothingToDo& e)
    {
        std::cout << "\nsphWaveFoam: " << e.what() << "\nEnd\n";
        return 0;
    }
    catch (const std::exception& e)     // FatalError, and whatever else escapes: one line, never an abort
    {
        // Before the time loop every rank reads the same input and meets the same error
        // (a file read by one rank only is agreed on: SphCase); inside it an error may be
        // one rank's, and the others would wait for it forever: it stops them all.
        if (comm && comm->size() > 1 && stepping)
        {
            std::cerr << "\n--> sphWaveFoam (rank " << comm->rank() << "): " << exceptionMessage(e) << "\n";
            comm->abort(1);
        }
        if (master) std::cerr << "\n--> sphWaveFoam: " << exceptionMessage(e) << "\n";
        return 1;
    }
}
