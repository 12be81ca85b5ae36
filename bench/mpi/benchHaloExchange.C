// The communication of a decomposed step without the physics: on a rectangular tank
// of N particles (columns of `depth` particles at spacing dx), the cost of a halo
// refresh, of a rebuild (ghosts dropped, migration, halo built again), of a global
// reduction, and the bytes they move. The figures the scaling model of
// docs/parallel.md takes from the machine (latency and bandwidth as the exchange
// sees them) and the halo sizes it predicts, measured.
//
//   mpirun -np R benchHaloExchange [-particles N] [-depth D] [-width W] [-repeats K]
//     N particles in all (default 1,000,000), D per column (default 1000),
//     W halo width in dx (default 4.3: support 2h = 4 dx and skin 0.15 h, h = 2 dx),
//     K timed repetitions (default 50; medians, with the range, over them).
// Prints one CSV header and line (rank 0).

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <mpi.h>

#include "halo.H"
#include "migration.H"
#include "particleRecord.H"
#include "reductions.H"
#include "slabDecomposition.H"

using namespace swf;

namespace {

struct Stats
{
    double median, low, high;
};

// Each repetition's time is the slowest rank's (the step waits for it).
Stats over(const Communicator& comm, std::vector<double> t)
{
    for (double& v : t) v = comm.max(v);
    std::sort(t.begin(), t.end());
    return {t[t.size() / 2], t.front(), t.back()};
}

template<class F>
std::vector<double> timed(int repeats, F&& f)
{
    std::vector<double> t;
    for (int k = 0; k < repeats; ++k)
    {
        MPI_Barrier(MPI_COMM_WORLD);
        const double t0 = MPI_Wtime();
        f();
        t.push_back(MPI_Wtime() - t0);
    }
    return t;
}

} // namespace

int main(int argc, char** argv)
{
    ParallelRun run(argc, argv);
    const Communicator& comm = run.world();
    long long particles = 1000000, depth = 1000;
    double width = 4.3;
    int repeats = 50;
    for (int a = 1; a + 1 < argc; a += 2)
    {
        const std::string o = argv[a];
        if (o == "-particles") particles = std::atoll(argv[a + 1]);
        else if (o == "-depth") depth = std::atoll(argv[a + 1]);
        else if (o == "-width") width = std::atof(argv[a + 1]);
        else if (o == "-repeats") repeats = std::atoi(argv[a + 1]);
        else
        {
            if (comm.master()) std::fprintf(stderr, "unknown option %s\n", o.c_str());
            return 1;
        }
    }
    const double dx = 0.01;
    const long long columns = std::max(1LL, particles / depth);

    // Each rank makes the columns of an equal share, then the balanced cut takes over.
    ParticleSet P;
    P.dx = dx;
    const long long c0 = columns * comm.rank() / comm.size(), c1 = columns * (comm.rank() + 1) / comm.size();
    for (long long c = c0; c < c1; ++c)
        for (long long k = 0; k < depth; ++k)
        {
            const std::size_t i = P.add((double(c) + 0.5) * dx, (double(k) + 0.5) * dx, ParticleType::fluid);
            P.id[i] = c * depth + k;
            P.rho[i] = 1000; P.mass[i] = 1000 * dx * dx;
        }
    const SlabDecomposition slabs = SlabDecomposition::balanced(comm, P.x, P.size());
    migrate(comm, slabs, P);

    Halo halo;
    halo.build(comm, slabs, P, width * dx);
    const double ghostsMean = double(comm.sum(std::int64_t(halo.nGhosts()))) / comm.size();
    const std::int64_t ghostsMax = comm.max(std::int64_t(halo.nGhosts()));
    const double bytesMax = double(comm.max(std::int64_t(halo.bytesPerRefresh())));
    const Stats refresh = over(comm, timed(repeats, [&] { halo.refresh(comm, P); }));
    const Stats reduce = over(comm, timed(repeats, [&] { (void)globalTimeStep(comm, 1e-4 * (comm.rank() + 1)); }));
    // A rebuild moves each particle by a fifth of dx first, as between two searches.
    const Stats rebuild = over(comm, timed(std::max(1, repeats / 5), [&] {
        halo.removeGhosts(P);
        for (auto& x : P.x) x += 0.2 * dx;
        migrate(comm, slabs, P);
        halo.build(comm, slabs, P, width * dx);
    }));

    if (comm.master())
    {
        std::printf("ranks,particles,depth,haloWidthDx,ghostsMean,ghostsMax,bytesPerRefreshMax,"
                    "refreshUs,refreshUsLow,refreshUsHigh,allreduceUs,allreduceUsLow,allreduceUsHigh,"
                    "rebuildMs,rebuildMsLow,rebuildMsHigh,repeats\n");
        std::printf("%d,%lld,%lld,%.3g,%.1f,%lld,%.0f,%.1f,%.1f,%.1f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%d\n", comm.size(),
                    columns * depth, depth, width, ghostsMean, (long long)ghostsMax, bytesMax, refresh.median * 1e6,
                    refresh.low * 1e6, refresh.high * 1e6, reduce.median * 1e6, reduce.low * 1e6, reduce.high * 1e6,
                    rebuild.median * 1e3, rebuild.low * 1e3, rebuild.high * 1e3, repeats);
    }
    return 0;
}
