#pragma once
// The quantities a step needs from all ranks at once, each one MPI_Allreduce
// (collective): the time step, the fastest particle, the mass, and whether the run
// has blown up anywhere (and where first, to name it in the error).
//
// The owned particles are P's slots [0, nOwned); ghosts are never counted.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>

#include "communicator.H"
#include "particleSet.H"

namespace swf {

// The smallest of the ranks' admissible time steps.
double globalTimeStep(const Communicator& comm, double localDt);

// max |v| over every rank's owned particles, of one type when given (0 when there are none).
double globalMaxSpeed(const Communicator& comm, const ParticleSet& P, std::size_t nOwned,
                      std::optional<ParticleType> type = std::nullopt);

// Sum of mass over every rank's owned particles, of one type when given.
double globalMass(const Communicator& comm, const ParticleSet& P, std::size_t nOwned,
                  std::optional<ParticleType> type = std::nullopt);

// Where a run went wrong: the lowest id of the particles any rank flagged, and its rank.
struct GlobalBlowUp
{
    bool found = false;
    std::int64_t id = -1;
    int rank = -1;
};

constexpr std::int64_t noBlowUp = std::numeric_limits<std::int64_t>::max();

// Every rank passes the lowest id it flagged, or noBlowUp. One allreduce when nothing
// was flagged (every step), a second only to find the rank.
GlobalBlowUp globalBlowUp(const Communicator& comm, std::int64_t lowestFlaggedId);

// The lowest id among owned particles with a position, velocity, density or pressure
// that is not finite; noBlowUp when all are.
std::int64_t lowestNonFiniteId(const ParticleSet& P, std::size_t nOwned);

} // namespace swf
