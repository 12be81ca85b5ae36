#pragma once
// A prescribed motion of a moving body's particles (the wavemaker's flap, later a
// piston). The solver calls move() at each sub-step; the body's particles then hold
// the exact position and velocity of the motion at that time, computed from their
// initial positions (x0, z0), so no error accumulates and a restart is exact.

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "dictionary.H"
#include "particleSet.H"

namespace swf {

class BodyMotion
{
public:
    virtual ~BodyMotion() = default;

    const std::string& bodyName() const { return bodyName_; }
    int bodyId() const { return bodyId_; }

    // Positions and velocities of the body's particles at time t.
    void move(ParticleSet& particles, double t) const;

    // Position, velocity and acceleration at time t of the body point that starts at (x0, z0).
    struct Kinematics { double x, z, u, w, ax, az; };
    virtual Kinematics kinematics(double x0, double z0, double t) const = 0;

    // What the motion is, in numbers, for the log.
    virtual void report(std::ostream& os) const = 0;

    // Representative speed of the generated waves (their celerity), 0 if none.
    virtual double waveCelerity() const { return 0; }
    // Period of the generated waves (the peak period of a spectrum), 0 if none.
    virtual double wavePeriod() const { return 0; }

protected:
    BodyMotion(const ParticleSet& particles, const std::string& bodyName, const Dictionary& dict);

private:
    std::string bodyName_;
    int bodyId_ = -1;
};

} // namespace swf
