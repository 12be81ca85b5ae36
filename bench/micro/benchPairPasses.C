// Google Benchmark of the hot pieces on fixed particle sets: a block of still water
// with 4 wall layers, N fluid particles, the paper's h = 1.33 dx and quintic kernel.
//   neighbour search (cell sort + list), kernel sums (+ Shepard), correction matrices,
//   forces (continuity + momentum, laminar viscosity, with and without correction).

#include <benchmark/benchmark.h>

#include <cmath>

#include "cellList.H"
#include "neighbourList.H"
#include "kernel.H"
#include "pairPasses.H"

using namespace swf;

namespace {

struct Block
{
    ParticleSet P;
    SphFields f;
    CellList cells;
    NeighbourList nl;
    QuinticKernel kernel;

    explicit Block(int fluidParticles)
    {
        const double dx = 0.01;
        const int nx = int(std::sqrt(2.0 * fluidParticles)), nz = fluidParticles / nx;
        for (int k = -4; k < nz; ++k)
            for (int i = -4; i < nx + 4; ++i)
            {
                const bool wall = k < 0 || i < 0 || i >= nx;
                // A small, fixed disorder so that the loops see real neighbour counts.
                const double jx = wall ? 0 : 0.05 * dx * std::sin(12.9898 * i + 78.233 * k);
                const double jz = wall ? 0 : 0.05 * dx * std::cos(39.346 * i + 11.135 * k);
                P.add((i + 0.5) * dx + jx, (k + 0.5) * dx + jz, wall ? ParticleType::wall : ParticleType::fluid);
            }
        P.dx = dx;
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            P.rho[i] = 1000 * (1 + 1e-3 * (nz * dx - P.z[i]));
            P.p[i] = 1000 * 9.81 * (nz * dx - P.z[i]);
            P.mass[i] = P.rho[i] * dx * dx;
            P.u[i] = 1e-3 * std::sin(P.x[i] * 50);
        }
        kernel = QuinticKernel(1.33 * dx);
        f.resize(P.size());
        cells.sortByCell(P, kernel.support() * 1.05);
        nl.build(cells, P, kernel.support() * 1.05);
        pairPasses::kernelSums<QuinticKernel, ShepardDensityFilter>(kernel, nl, P, f);
    }
};

void neighbourSearch(benchmark::State& state)
{
    Block b(int(state.range(0)));
    for (auto _ : state)
    {
        b.cells.sortByCell(b.P, b.kernel.support() * 1.05);
        b.nl.build(b.cells, b.P, b.kernel.support() * 1.05);
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(b.P.size()));
}

// Decoding every particle's neighbours into the passes' stack buffer (their common
// first step).
void gatherNeighbours(benchmark::State& state)
{
    Block b(int(state.range(0)));
    for (auto _ : state)
    {
        std::uint64_t sum = 0;
        std::uint32_t js[NeighbourList::maxNeighbours];
        for (std::size_t i = 0; i < b.P.size(); ++i)
        {
            const int count = b.nl.gather(i, js);
            sum += js[count / 2];
        }
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(b.nl.pairs()));
}

void kernelSumsShepard(benchmark::State& state)
{
    Block b(int(state.range(0)));
    for (auto _ : state) pairPasses::kernelSums<QuinticKernel, ShepardDensityFilter>(b.kernel, b.nl, b.P, b.f);
    state.SetItemsProcessed(state.iterations() * std::int64_t(b.nl.pairs()));
}

void correctionMatrices(benchmark::State& state)
{
    Block b(int(state.range(0)));
    BonetLokCorrection c;
    for (auto _ : state) benchmark::DoNotOptimize(pairPasses::correctionMatrices(b.kernel, c, b.nl, b.P, b.f));
    state.SetItemsProcessed(state.iterations() * std::int64_t(b.nl.pairs()));
}

template<class Correction>
void forces(benchmark::State& state)
{
    Block b(int(state.range(0)));
    Correction c;
    LaminarViscosity visc{1e-6, 0.01 * b.kernel.h * b.kernel.h};
    for (auto _ : state)
        pairPasses::forces(b.kernel, c, visc, NoDensityDiffusion{}, b.nl, b.P, b.f, 0.0, -9.81, true);
    state.SetItemsProcessed(state.iterations() * std::int64_t(b.nl.pairs()));
}

} // namespace

BENCHMARK(neighbourSearch)->Arg(4096)->Arg(65536)->Unit(benchmark::kMillisecond);
BENCHMARK(gatherNeighbours)->Arg(4096)->Arg(65536)->Unit(benchmark::kMillisecond);
BENCHMARK(kernelSumsShepard)->Arg(4096)->Arg(65536)->Unit(benchmark::kMillisecond);
BENCHMARK(correctionMatrices)->Arg(4096)->Arg(65536)->Unit(benchmark::kMillisecond);
BENCHMARK(forces<NoKernelGradientCorrection>)->Arg(4096)->Arg(65536)->Unit(benchmark::kMillisecond);
BENCHMARK(forces<BonetLokCorrection>)->Arg(4096)->Arg(65536)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
