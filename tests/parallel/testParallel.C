// Domain decomposition on a tank known to every rank (parallelTestTools.H): each test
// distributes it, acts, and compares every particle with the reference. Run under
// mpirun on 1, 2 and 4 ranks (tests/parallel/CMakeLists.txt); every rank checks its
// own particles, and the collectives are called by all ranks in the same order
// (local checks are EXPECTs, so a failure on one rank cannot leave the others waiting).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "halo.H"
#include "migration.H"
#include "parallelTestTools.H"
#include "particleRecord.H"
#include "reductions.H"
#include "slabDecomposition.H"

using namespace swf;
using namespace swf::test;

namespace {

// The distributed tank after one balanced decomposition and migration.
struct Decomposed
{
    Communicator comm = Communicator::world();
    ParticleSet ref = referenceTank();
    ParticleSet P;
    SlabDecomposition slabs;

    explicit Decomposed(Start start = Start::roundRobin)
    {
        P = scatter(ref, comm, start);
        if (start == Start::onMaster) broadcastSetData(comm, P);
        slabs = SlabDecomposition::balanced(comm, P.x, P.size());
        migrate(comm, slabs, P);
    }

    // The first owned particle that differs from the reference, or "".
    std::string firstDifference(std::size_t n) const
    {
        for (std::size_t i = 0; i < n; ++i)
            if (auto d = difference(P, i, ref); !d.empty()) return d;
        return "";
    }
    // Owned particles outside this rank's slab.
    std::size_t misplaced() const
    {
        std::size_t n = 0;
        for (std::size_t i = 0; i < P.size(); ++i) n += slabs.ownerOf(P.x[i]) != comm.rank();
        return n;
    }
    // Every id of the tank owned by exactly one rank.
    bool eachIdOnce() const
    {
        auto ids = comm.allGather(std::span<const std::int64_t>(P.id));
        std::sort(ids.begin(), ids.end());
        std::vector<std::int64_t> all(ref.size());
        std::iota(all.begin(), all.end(), 0);
        return ids == all;
    }
};

// The reference's particles that rank r, not owning them, must see as ghosts: their x
// within `width` of r's slab.
std::vector<std::int64_t> expectedGhosts(const ParticleSet& ref, const SlabDecomposition& slabs, int r, double width)
{
    const double inf = std::numeric_limits<double>::infinity();
    const double lo = r == 0 ? -inf : slabs.cuts()[std::size_t(r) - 1];
    const double hi = r == slabs.nSlabs() - 1 ? inf : slabs.cuts()[std::size_t(r)];
    std::vector<std::int64_t> ids;
    for (std::size_t k = 0; k < ref.size(); ++k)
    {
        const double x = ref.x[k];
        if (x >= lo && x < hi) continue;
        if ((x < lo ? lo - x : x - hi) < width) ids.push_back(ref.id[k]);
    }
    std::sort(ids.begin(), ids.end());
    return ids;
}

} // namespace

TEST(SlabDecomposition, referenceTankIsAsDescribed)
{
    const ParticleSet ref = referenceTank();
    // 120 flat columns of 30 and 80 on the beach, each with its wall particle.
    EXPECT_EQ(ref.size(), 5040u);
    EXPECT_EQ(ref.count(ParticleType::wall), 200u);
    EXPECT_EQ(ref.count(ParticleType::body), 90u);
    // The tallest column (31 with its wall particle) bounds the balance below.
    std::map<double, int> column;
    for (double x : ref.x) ++column[x];
    EXPECT_EQ(column.size(), 200u);
    EXPECT_EQ(std::max_element(column.begin(), column.end(), [](auto& a, auto& b) { return a.second < b.second; })->second, 31);
}

TEST(SlabDecomposition, balancedByCountWithinOneColumn)
{
    Decomposed d;
    const auto& cuts = d.slabs.cuts();
    ASSERT_EQ(int(cuts.size()), d.comm.size() - 1);
    EXPECT_TRUE(std::is_sorted(cuts.begin(), cuts.end()));
    EXPECT_EQ(d.misplaced(), 0u);
    // Each cut midway between the columns on its two sides.
    for (double cut : cuts)
    {
        double below = -1e300, above = 1e300;
        for (double x : d.ref.x) (x < cut ? below : above) = x < cut ? std::max(below, x) : std::min(above, x);
        EXPECT_NEAR(cut - below, 0.5 * dx, 1e-12) << "cut at " << cut;
        EXPECT_NEAR(above - cut, 0.5 * dx, 1e-12) << "cut at " << cut;
    }

    // Within the threshold, and better: off by at most one column (31 particles) per rank.
    const double imb = imbalance(d.comm, d.P.size());
    const double mean = double(d.ref.size()) / d.comm.size();
    EXPECT_LE(imb, SlabDecomposition::defaultRebalanceThreshold);
    EXPECT_LE(imb, 1.0 + 31.0 / mean + 1e-12) << "more than one column off the ideal";
    EXPECT_FALSE(needsRebalance(d.comm, d.P.size()));
    EXPECT_DOUBLE_EQ(imb, imbalanceOf(countPerSlab(d.ref, d.slabs)));

    // The tank needs the balance: equal widths leave the beach's ranks with less.
    if (d.comm.size() > 1)
    {
        EXPECT_GT(imbalanceOf(countPerSlab(d.ref, SlabDecomposition::uniform(0.0, 2.0, d.comm.size()))), 1.15);
    }
}

TEST(Migration, scattersASetReadOnOneRank)
{
    Decomposed d(Start::onMaster);
    EXPECT_EQ(d.P.bodyNames, d.ref.bodyNames);
    EXPECT_EQ(d.P.dx, d.ref.dx);
    EXPECT_EQ(d.misplaced(), 0u);
    EXPECT_EQ(d.firstDifference(d.P.size()), "");
    EXPECT_TRUE(d.eachIdOnce());
    EXPECT_LE(imbalance(d.comm, d.P.size()), SlabDecomposition::defaultRebalanceThreshold);
}

TEST(Migration, particleCrossingASlabBoundaryKeepsItsIdAndState)
{
    Decomposed d;
    const int n = d.comm.size();
    // Across each cut, the last particle left of it moves to the middle of the slab on its
    // right, the first right of it to the middle of the slab on its left, each with a new
    // state: the same on every rank's reference, and on the owner's particle.
    std::vector<std::int64_t> moved;
    auto middle = [&](int r) {
        const double lo = d.slabs.lower(r), hi = d.slabs.upper(r);
        return std::isinf(lo) ? hi - 0.3 * dx : std::isinf(hi) ? lo + 0.3 * dx : 0.5 * (lo + hi);
    };
    for (int k = 1; k < n; ++k)
    {
        const double cut = d.slabs.cuts()[std::size_t(k) - 1];
        std::size_t left = 0, right = 0;
        double xl = -1e300, xr = 1e300;
        for (std::size_t q = 0; q < d.ref.size(); ++q)
        {
            if (d.ref.x[q] < cut && d.ref.x[q] > xl) { xl = d.ref.x[q]; left = q; }
            if (d.ref.x[q] >= cut && d.ref.x[q] < xr) { xr = d.ref.x[q]; right = q; }
        }
        for (auto [q, to] : {std::pair{left, k}, std::pair{right, k - 1}})
        {
            ParticleSet& R = d.ref;
            R.x[q] = middle(to); R.z[q] += 0.001;
            R.u[q] = 7.0 + double(q); R.w[q] = -3.0; R.rho[q] = 1013.25; R.p[q] = 42.0 + double(q);
            R.mass[q] = 0.2; R.x0[q] = -1.0; R.z0[q] = -2.0;
            moved.push_back(R.id[q]);
            for (std::size_t i = 0; i < d.P.size(); ++i)
                if (d.P.id[i] == R.id[q]) ParticleRecord::of(R, q).writeTo(d.P, i);
        }
    }
    const std::size_t before = d.P.size();
    const MigrationStats stats = migrate(d.comm, d.slabs, d.P);
    EXPECT_EQ(d.comm.sum(std::int64_t(stats.sent)), 2 * (n - 1));
    EXPECT_EQ(d.comm.sum(std::int64_t(stats.received)), 2 * (n - 1));
    EXPECT_EQ(d.P.size(), before - stats.sent + stats.received);
    for (auto id : moved)
    {
        std::int64_t here = 0;
        for (std::size_t i = 0; i < d.P.size(); ++i)
            if (d.P.id[i] == id)
            {
                ++here;
                EXPECT_EQ(d.slabs.ownerOf(d.P.x[i]), d.comm.rank()) << "particle " << id << " on the wrong rank";
                EXPECT_EQ(difference(d.P, i, d.ref), "");
            }
        EXPECT_EQ(d.comm.sum(here), 1) << "particle " << id << " is not on exactly one rank";
    }
    EXPECT_EQ(d.misplaced(), 0u);
    EXPECT_EQ(d.firstDifference(d.P.size()), "");
    EXPECT_TRUE(d.eachIdOnce());
}

TEST(Migration, conservesCountMassAndIdentityThroughManyMigrations)
{
    Decomposed d(Start::onMaster);
    double mass0 = 0;
    for (double m : d.ref.mass) mass0 += m;
    int rebalances = 0;
    // Twelve rounds of moves of up to 7 columns each way, a migration after each, and a new
    // decomposition whenever the imbalance passes the threshold.
    for (int round = 0; round < 12; ++round)
    {
        auto shift = [round](std::int64_t id) { return 0.07 * std::sin(1.3 * double(id) + 0.1 * round); };
        for (std::size_t q = 0; q < d.ref.size(); ++q) d.ref.x[q] += shift(d.ref.id[q]);
        for (std::size_t i = 0; i < d.P.size(); ++i) d.P.x[i] += shift(d.P.id[i]);
        migrate(d.comm, d.slabs, d.P);
        if (needsRebalance(d.comm, d.P.size()))
        {
            ++rebalances;
            d.slabs = SlabDecomposition::balanced(d.comm, d.P.x, d.P.size());
            migrate(d.comm, d.slabs, d.P);
        }
        SCOPED_TRACE("round " + std::to_string(round));
        EXPECT_EQ(d.comm.sum(std::int64_t(d.P.size())), std::int64_t(d.ref.size()));
        EXPECT_NEAR(globalMass(d.comm, d.P, d.P.size()), mass0, 1e-13 * mass0);
        EXPECT_EQ(d.misplaced(), 0u);
        EXPECT_EQ(d.firstDifference(d.P.size()), "");
        EXPECT_TRUE(d.eachIdOnce());
        EXPECT_LE(imbalance(d.comm, d.P.size()), SlabDecomposition::defaultRebalanceThreshold);
    }
    RecordProperty("rebalances", rebalances);
}

TEST(Halo, holdsExactlyTheParticlesWithinTheHaloWidthOfItsSlab)
{
    // 3.3 dx: a support of 2.6 dx and a skin; 0.7 m: wider than a slab on 4 ranks, so
    // the ghosts come from several ranks.
    for (double width : {3.3 * dx, 0.7})
    {
        SCOPED_TRACE("halo width " + std::to_string(width));
        Decomposed d;
        const ParticleSet owned = d.P;
        Halo halo;
        halo.build(d.comm, d.slabs, d.P, width);
        const std::size_t n = halo.nOwned();
        EXPECT_EQ(n, owned.size());
        EXPECT_EQ(d.P.size(), n + halo.nGhosts());

        // The owned particles are untouched, the ghosts appended after them.
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_EQ(d.P.id[i], owned.id[i]);
        EXPECT_EQ(d.firstDifference(n), "");

        std::vector<std::int64_t> ghosts;
        for (std::size_t k = 0; k < halo.nGhosts(); ++k)
        {
            const std::uint32_t s = halo.ghostSlot(k);
            EXPECT_EQ(s, n + k);
            ghosts.push_back(d.P.id[s]);
            EXPECT_EQ(difference(d.P, s, d.ref), "");
            EXPECT_EQ(halo.ghostOwnerRank(k), d.slabs.ownerOf(d.P.x[s]));
        }
        std::sort(ghosts.begin(), ghosts.end());
        const auto expected = expectedGhosts(d.ref, d.slabs, d.comm.rank(), width);
        EXPECT_EQ(ghosts, expected) << "the halo differs from the particles within " << width << " m of the slab";
        if (d.comm.size() > 1) { EXPECT_FALSE(expected.empty()); }

        // The owner's rank and slot name the particle: each rank's owned ids, seen by all.
        std::vector<std::size_t> offsets;
        const auto bytes = d.comm.allGatherBytes(
            {reinterpret_cast<const unsigned char*>(d.P.id.data()), n * sizeof(std::int64_t)}, &offsets);
        std::size_t wrongOwner = 0;
        for (std::size_t k = 0; k < halo.nGhosts(); ++k)
        {
            const std::size_t r = std::size_t(halo.ghostOwnerRank(k));
            const std::size_t at = offsets[r] + halo.ghostOwnerIndex(k) * sizeof(std::int64_t);
            std::int64_t id = -1;
            if (at + sizeof id <= offsets[r + 1]) std::memcpy(&id, bytes.data() + at, sizeof id);
            wrongOwner += id != d.P.id[halo.ghostSlot(k)];
        }
        EXPECT_EQ(wrongOwner, 0u) << "ghosts whose owner rank and index do not hold them";

        halo.removeGhosts(d.P);
        EXPECT_EQ(d.P.size(), n);
        EXPECT_EQ(d.firstDifference(n), "");
    }
}

TEST(Halo, refreshGivesTheGhostsTheOwnersNewState)
{
    Decomposed d;
    Halo halo;
    halo.build(d.comm, d.slabs, d.P, 3.3 * dx);
    EXPECT_EQ(d.comm.sum(std::int64_t(halo.bytesPerRefresh())),
              d.comm.sum(std::int64_t(halo.nGhosts())) * std::int64_t(sizeof(GhostState)));

    std::vector<std::uint8_t> isGhost;
    auto markGhosts = [&] {
        isGhost.assign(d.P.size(), 0);
        for (std::size_t k = 0; k < halo.nGhosts(); ++k) isGhost[halo.ghostSlot(k)] = 1;
    };
    // A new state for every particle (less than a skin of motion, as within a step),
    // applied to the reference and to the owned particles only.
    auto newState = [&](int round) {
        auto set = [round](ParticleSet& S, std::size_t i) {
            const double id = double(S.id[i]);
            S.x[i] += 0.05 * dx * std::sin(id + round); S.z[i] += 0.05 * dx * std::cos(id);
            S.u[i] = 2.0 + 0.01 * id + round; S.w[i] = -id; S.rho[i] = 990.0 + 0.1 * id * (round + 1);
            S.p[i] = -5.0 * id; S.mass[i] = 0.3 + 1e-6 * id * (round + 1);
        };
        for (std::size_t q = 0; q < d.ref.size(); ++q) set(d.ref, q);
        for (std::size_t i = 0; i < d.P.size(); ++i) if (!isGhost[i]) set(d.P, i);
    };
    // A derived field: 1 / (id + 1) on the owned particles, NaN on the ghosts until refreshed.
    std::vector<double> V(d.P.size());
    auto fillV = [&] {
        for (std::size_t i = 0; i < d.P.size(); ++i)
            V[i] = isGhost[i] ? std::numeric_limits<double>::quiet_NaN() : 1.0 / double(d.P.id[i] + 1);
    };
    auto check = [&] {
        std::size_t wrongV = 0;
        for (std::size_t i = 0; i < d.P.size(); ++i)
        {
            EXPECT_EQ(difference(d.P, i, d.ref), "") << (isGhost[i] ? "ghost" : "owned");
            wrongV += !(V[i] == 1.0 / double(d.P.id[i] + 1));
        }
        EXPECT_EQ(wrongV, 0u) << "slots with a derived field not refreshed";
    };

    markGhosts();
    newState(1);
    fillV();
    // Until the refresh every ghost still has the old state.
    std::size_t stale = 0;
    for (std::size_t k = 0; k < halo.nGhosts(); ++k) stale += !difference(d.P, halo.ghostSlot(k), d.ref).empty();
    EXPECT_EQ(stale, halo.nGhosts());
    if (d.comm.size() > 1) { EXPECT_GT(d.comm.sum(std::int64_t(halo.nGhosts())), 0); }
    halo.refresh(d.comm, d.P);
    halo.refreshFields(d.comm, {&V});
    {
        SCOPED_TRACE("after a refresh");
        check();
    }

    // A cell sort of owned and ghost slots together (a shuffle here), followed by the
    // halo: the next refresh still finds every ghost.
    std::vector<std::uint32_t> order(d.P.size());
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), std::mt19937(unsigned(d.comm.rank()) + 7u));
    d.P.reorder(order);
    halo.reorder(order);
    markGhosts();
    newState(2);
    fillV();
    halo.refresh(d.comm, d.P);
    halo.refreshFields(d.comm, {&V});
    {
        SCOPED_TRACE("after a reorder and a refresh");
        check();
    }
    const std::size_t n = halo.nOwned();
    halo.removeGhosts(d.P);
    EXPECT_EQ(d.P.size(), n);
    EXPECT_EQ(d.firstDifference(n), "");
    EXPECT_TRUE(d.eachIdOnce());
}

TEST(Rebalance, triggersPastTheThresholdAndRestoresTheBalance)
{
    Decomposed d;
    const double threshold = SlabDecomposition::defaultRebalanceThreshold;
    EXPECT_FALSE(needsRebalance(d.comm, d.P.size()));
    if (d.comm.size() == 1)
    {
        EXPECT_EQ(imbalance(d.comm, d.P.size()), 1.0);
        return;
    }
    // The tank squeezed into its first half: the old slabs of the right half empty out.
    for (std::size_t q = 0; q < d.ref.size(); ++q) d.ref.x[q] *= 0.5;
    for (std::size_t i = 0; i < d.P.size(); ++i) d.P.x[i] *= 0.5;
    migrate(d.comm, d.slabs, d.P);
    const double imb = imbalance(d.comm, d.P.size());
    EXPECT_GT(imb, threshold);
    EXPECT_TRUE(needsRebalance(d.comm, d.P.size()));
    EXPECT_FALSE(needsRebalance(d.comm, d.P.size(), imb + 1e-9)) << "the threshold given is not the one used";
    EXPECT_TRUE(needsRebalance(d.comm, d.P.size(), imb - 1e-9));

    d.slabs = SlabDecomposition::balanced(d.comm, d.P.x, d.P.size());
    migrate(d.comm, d.slabs, d.P);
    EXPECT_FALSE(needsRebalance(d.comm, d.P.size()));
    EXPECT_LE(imbalance(d.comm, d.P.size()), threshold);
    EXPECT_EQ(d.misplaced(), 0u);
    EXPECT_EQ(d.firstDifference(d.P.size()), "");
    EXPECT_TRUE(d.eachIdOnce());
}

TEST(Reductions, timeStepSpeedMassAndBlowUpAreGlobal)
{
    Decomposed d;
    const int n = d.comm.size(), me = d.comm.rank();
    // The smallest step is the last rank's: rank 0 learns it only through the reduction.
    EXPECT_DOUBLE_EQ(globalTimeStep(d.comm, 1.0 - 0.1 * me), 1.0 - 0.1 * (n - 1));

    double vmax = 0, wallVmax = 0, mass = 0, fluidMass = 0;
    for (std::size_t q = 0; q < d.ref.size(); ++q)
    {
        const double v = std::sqrt(d.ref.u[q] * d.ref.u[q] + d.ref.w[q] * d.ref.w[q]);
        vmax = std::max(vmax, v);
        if (d.ref.type[q] == std::uint8_t(ParticleType::wall)) wallVmax = std::max(wallVmax, v);
        mass += d.ref.mass[q];
        if (d.ref.isFluid(q)) fluidMass += d.ref.mass[q];
    }
    EXPECT_DOUBLE_EQ(globalMaxSpeed(d.comm, d.P, d.P.size()), vmax);
    EXPECT_DOUBLE_EQ(globalMaxSpeed(d.comm, d.P, d.P.size(), ParticleType::wall), wallVmax);
    EXPECT_LT(wallVmax, vmax);
    EXPECT_NEAR(globalMass(d.comm, d.P, d.P.size()), mass, 1e-13 * mass);
    EXPECT_NEAR(globalMass(d.comm, d.P, d.P.size(), ParticleType::fluid), fluidMass, 1e-13 * fluidMass);

    // Gauges: each value from the rank that owns the gauge's x, zeros from the others.
    const std::vector<double> gaugeX{0.05, 0.995, 1.005, 1.5, 1.99};
    std::vector<double> gauges(gaugeX.size(), 0.0);
    for (std::size_t g = 0; g < gaugeX.size(); ++g)
        if (d.slabs.ownerOf(gaugeX[g]) == me) gauges[g] = 10.0 * gaugeX[g] + me;
    d.comm.sum(gauges);
    for (std::size_t g = 0; g < gaugeX.size(); ++g)
        EXPECT_DOUBLE_EQ(gauges[g], 10.0 * gaugeX[g] + d.slabs.ownerOf(gaugeX[g])) << "gauge " << g;

    const GlobalBlowUp none = globalBlowUp(d.comm, lowestNonFiniteId(d.P, d.P.size()));
    EXPECT_FALSE(none.found);

    // Bad values on particles spread over the tank; the report names the lowest id and its rank.
    auto spoil = [&](std::int64_t id, auto&& what) {
        for (std::size_t i = 0; i < d.P.size(); ++i) if (d.P.id[i] == id) what(i);
    };
    spoil(4000, [&](std::size_t i) { d.P.p[i] = std::numeric_limits<double>::quiet_NaN(); });
    spoil(1234, [&](std::size_t i) { d.P.rho[i] = std::numeric_limits<double>::infinity(); });
    spoil(777, [&](std::size_t i) { d.P.u[i] = std::numeric_limits<double>::quiet_NaN(); });
    const GlobalBlowUp first = globalBlowUp(d.comm, lowestNonFiniteId(d.P, d.P.size()));
    EXPECT_TRUE(first.found);
    EXPECT_EQ(first.id, 777);
    EXPECT_EQ(first.rank, d.slabs.ownerOf(d.ref.x[777]));

    spoil(50, [&](std::size_t i) { d.P.z[i] = -std::numeric_limits<double>::infinity(); });
    const GlobalBlowUp lower = globalBlowUp(d.comm, lowestNonFiniteId(d.P, d.P.size()));
    EXPECT_EQ(lower.id, 50);
    EXPECT_EQ(lower.rank, d.slabs.ownerOf(d.ref.x[50]));
}
