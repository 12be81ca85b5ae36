#pragma once
// surgeFront: the leading edge of a surge along the bottom during the run (the dam-break
// front of Martin & Moyce 1952 and Koshizuka & Oka 1996, physics.md sec. 7).
//
//   front
//   {
//       type            surgeFront;
//       sampleInterval  0.005;     // [s]; 0 (default) samples every time step
//       maxHeight       0.073;     // [m] above the bottom; default: no limit (all fluid)
//       bottom          0;         // [m] z of the floor; default: the lowest fluid
//                                  //     particle at the start (z0) less dx/2 (the wall surface)
//       minParticles    3;         // default 3: the front's particle and two neighbours; 1 to 13
//   }
//
// Checked: maxHeight > 0, bottom within the tank, minParticles at most 13 (the lattice
// points within 2 dx); sampleInterval as functionObject.H.
//
// The front is the largest x of a fluid particle i that lies within maxHeight of the
// bottom (z_i - bottom <= maxHeight) and is not an isolated droplet: at least
// minParticles fluid particles (i itself included, any height) lie within 2 dx of it,
// |r_j - r_i| <= 2 dx, dx the initial particle spacing. A spray of one or two particles
// ahead of the surge is thus ignored; a thin tongue of the surge, a row or more thick, is not.
// The front moves towards +x (a column at the left of its tank).
//
// Writes postProcessing/<name>/<startTime>/surgeFront.dat: a header stating the
// definition, then "# Time  xFront" and one line per sample [s m] (NaN when no particle
// qualifies), the start time included. Lines are flushed as they are written.

#include <fstream>

#include "functionObject.H"

namespace swf {

class SurgeFront : public FunctionObject
{
public:
    SurgeFront(const std::string& name, const Dictionary& dict, const RunTime& runTime, const SphSolver& solver);

    void start(const SphSolver& solver, const RunTime& runTime) override;
    void execute(const SphSolver& solver, const RunTime& runTime) override;

    // The front of a particle set by the definition above (NaN when no particle qualifies).
    static double front(const ParticleSet& P, double bottom, double maxHeight, int minParticles);

    double bottom() const { return bottom_; }

private:
    double sampleInterval_ = 0, nextSample_ = 0;
    double maxHeight_ = 0, bottom_ = 0;
    int minParticles_ = 3;
    std::ofstream out_;

    void write(const SphSolver& solver, double t);
};

} // namespace swf
