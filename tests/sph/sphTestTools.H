#pragma once
// Shared helpers of the SPH unit tests: lattice blocks of particles and their
// neighbour lists, built the way the solver builds them (cell sort, then a list with
// a skin beyond the kernel support).

#include <cstdint>
#include <random>

#include "cellList.H"
#include "neighbourList.H"
#include "particleSet.H"
#include "sphFields.H"

namespace swf::test {

// nx x nz fluid particles on the lattice ((i+1/2) dx, (k+1/2) dx), each moved by a
// uniform random offset in [-jitter, jitter]^2 (jitter in units of dx).
inline ParticleSet latticeBlock(int nx, int nz, double dx, double jitter = 0, unsigned seed = 12345)
{
    ParticleSet P;
    P.dx = dx;
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> U(-jitter, jitter);
    for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i)
        {
            double ox = 0, oz = 0;
            if (jitter > 0) { ox = U(gen); oz = U(gen); }
            P.add((i + 0.5 + ox) * dx, (k + 0.5 + oz) * dx, ParticleType::fluid);
        }
    for (std::size_t i = 0; i < P.size(); ++i) P.rho[i] = 1000;
    return P;
}

// Cell sort + neighbour list with the solver's 10 % skin: neighbours beyond the support
// are in the list and must not count.
struct Neighbourhood
{
    CellList cells;
    NeighbourList nl;
    SphFields f;

    void build(ParticleSet& P, double support)
    {
        cells.sortByCell(P, 1.1 * support);
        nl.build(cells, P, 1.1 * support);
        f.resize(P.size());
    }
};

} // namespace swf::test
