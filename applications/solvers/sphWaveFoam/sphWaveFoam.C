// sphWaveFoam: weakly compressible SPH solver for numerical wave tanks with a flap
// wavemaker (physics.md; Ozbulut, "Modeling of a numerical regular wave generator tank
// by SPH"). The loop below is the paper's section 2.4, one line per sub-step.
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
            const double t = runTime.value();
            solver->searchNeighbours();                   // cell list on r^n
            solver->evaluateRates(false);                 // V, L, free surface, p^n, drho/dt^n, a^n
            const double dt = runTime.adjustDeltaT(solver->stableDeltaT());
            solver->predict(t, dt);                       // v, r, rho to n+1/2; wavemaker to t + dt/2
            solver->evaluateRates(true);                  // Shepard filter, p, a^(n+1/2)
            solver->correct(dt);                          // v, rho to n+1
            solver->correctFreeSurfaceVelocity();         // eq. 16
            solver->updatePositions(t, dt);               // r^(n+1); wavemaker to t + dt
            solver->shift(dt);                            // eq. 17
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
