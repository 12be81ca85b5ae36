// sphWaveFoam: weakly compressible SPH solver for numerical wave tanks with a flap
// wavemaker (physics.md; Ozbulut, "Modeling of a numerical regular wave generator tank
// by SPH"). The loop below is the paper's section 2.4: a step, the checks, the function
// objects, the writes.
//
//   sphWaveFoam [-case DIR]
//
// Reads system/controlDict, system/sphSchemes, constant/{transportProperties,g,waveProperties}
// and the start time; writes time folders, the .pvd, and postProcessing/ of the function
// objects. SIGINT/SIGTERM write the current time and stop; a blow-up stops with the step,
// the time, the particle and the reason, keeping the last good time folder.

#include <csignal>
#include <iostream>

#include "argList.H"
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
    args.parse(argc, argv);
    applyThreadDefaults(argv);   // may restart once with OMP_WAIT_POLICY set (threading.H)
    try
    {
        args.printBanner(std::cout);
        SphCase tank(args.caseDir());
        RunTime& runTime = *tank.runTime;
        auto solver = tank.makeSolver();
        FunctionObjectList functions(tank.controlDict, runTime, *solver);
        ProgressLog log(std::cout, tank, *solver);
        if (const BlowUp b = solver->check(); b.happened)
        {
            log.blowUp(b, 0);
            return 2;
        }
        std::signal(SIGINT, requestStop);
        std::signal(SIGTERM, requestStop);

        while (runTime.running())
        {
            // One step of the paper's algorithm (SphSolver::step, physics.md sec. 5):
            // neighbour search; kernel sums, free surface, boundary, forces at t^n;
            // predict to t + dt/2 with the wavemaker; the same with the density filter;
            // correct to t + dt; free-surface velocity correction; positions and the
            // wavemaker at t + dt; shifting. The log lists the stages of this case.
            const double dt = solver->step(runTime);
            runTime.advance(dt);

            if (const BlowUp b = solver->check(); b.happened)
            {
                log.blowUp(b, dt);
                return 2;
            }
            functions.execute(*solver, runTime);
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
        return 0;
    }
    catch (const NothingToDo& e)
    {
        std::cout << "\nsphWaveFoam: " << e.what() << "\nEnd\n";
        return 0;
    }
    catch (const std::exception& e)     // FatalError, and whatever else escapes: one line, never an abort
    {
        std::cerr << "\n--> sphWaveFoam: " << exceptionMessage(e) << "\n";
        return 1;
    }
}
