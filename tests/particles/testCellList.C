// Cell list and neighbour list (cellList.H, neighbourList.H): the neighbour lists equal a
// brute-force search (in ascending order, as the passes rely on), sortByCell is a stable
// permutation that keeps every array with its particle, crowded particles keep all their
// neighbours, and a pile-up beyond the passes' buffers is an error, not a cut list.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "cellList.H"
#include "neighbourList.H"

using namespace swf;

namespace {

// Random particles in a 1 x 0.4 box, with a denser clump and some exact duplicates of
// lattice coordinates (points on cell faces); `tall` swaps x and z (a 0.4 x 1 box).
ParticleSet randomParticles(std::size_t n, unsigned seed, bool tall = false)
{
    ParticleSet P;
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> U(0, 1), V(0, 0.4), C(0.5, 0.53);
    for (std::size_t i = 0; i < n; ++i)
    {
        double x = U(gen), z = V(gen);
        if (i % 7 == 0) { x = C(gen); z = C(gen) - 0.3; }
        if (i % 11 == 0) { x = 0.01 * std::round(x * 100); z = 0.01 * std::round(z * 100); }
        if (tall) std::swap(x, z);
        const auto t = i % 3 == 0 ? ParticleType::wall : ParticleType::fluid;
        P.add(x, z, t, i % 5 == 0 ? 0 : -1);
        P.u[i] = x + 10;      // arrays that must travel with their particle
        P.w[i] = z - 10;
        P.rho[i] = 1000 + double(i);
        P.mass[i] = 2 * double(i);
    }
    P.bodyNames = {"b"};
    return P;
}

// Neighbours of i within `radius` by testing every pair (the same strict < as the list).
std::vector<std::uint32_t> bruteForce(const ParticleSet& P, std::size_t i, double radius)
{
    std::vector<std::uint32_t> out;
    for (std::size_t j = 0; j < P.size(); ++j)
    {
        if (j == i) continue;
        const double ex = P.x[i] - P.x[j], ez = P.z[i] - P.z[j];
        if (ex * ex + ez * ez < radius * radius) out.push_back(std::uint32_t(j));
    }
    return out;
}

void expectSameAsBruteForce(const NeighbourList& nl, const ParticleSet& P, double radius, const std::string& what)
{
    ASSERT_EQ(nl.size(), P.size());
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        std::vector<std::uint32_t> got(NeighbourList::maxNeighbours);
        got.resize(std::size_t(nl.gather(i, got.data())));
        // bruteForce lists j in ascending order: so must the list (the passes' sums
        // follow it, and restarts rely on a fixed order).
        const auto expect = bruteForce(P, i, radius);
        EXPECT_EQ(got, expect) << what << ": particle " << i;
        EXPECT_EQ(nl.count(i), expect.size());
        pairs += expect.size();
    }
    EXPECT_EQ(nl.pairs(), pairs);
}

} // namespace

TEST(CellList, neighbourListEqualsBruteForce)
{
    const double radius = 0.03;
    // Cells equal to the radius (the solver's choice), smaller (reach 2 or 3 cells) and larger.
    // A wide box (long rows of cells) and a tall one (short rows).
    for (bool tall : {false, true})
    for (double cellOverRadius : {1.0, 0.5, 0.37, 1.7})
    {
        ParticleSet P = randomParticles(3000, 42, tall);
        CellList cells;
        cells.sortByCell(P, cellOverRadius * radius);
        NeighbourList nl;
        nl.build(cells, P, radius);
        expectSameAsBruteForce(nl, P, radius, (tall ? "tall, cell/radius " : "wide, cell/radius ") + std::to_string(cellOverRadius));
        std::size_t most = 0;
        for (std::size_t i = 0; i < P.size(); ++i) most = std::max<std::size_t>(most, nl.count(i));
        EXPECT_GT(most, 10u);    // the test did see crowded neighbourhoods
    }
}

TEST(CellList, offsetWidthFollowsTheOccupiedCells)
{
    // Two clumps of 130 particles two cells apart, with an empty cell between them: no
    // particle has more than 130 candidates in its row, so one byte per neighbour holds,
    // though the empty cell's range spans 260 particles.
    ParticleSet P;
    for (int k = 0; k < 130; ++k)
    {
        P.add(0.0003 * k, 0.0002 * (k % 7), ParticleType::fluid);
        P.add(0.2 + 0.0003 * k, 0.0002 * (k % 7), ParticleType::fluid);
    }
    CellList cells;
    cells.sortByCell(P, 0.1);
    ASSERT_EQ(cells.nx(), 3);
    ASSERT_EQ(cells.cellStart(2) - cells.cellStart(1), 0u);    // the middle cell is empty
    NeighbourList nl;
    nl.build(cells, P, 0.1);
    EXPECT_EQ(nl.offsetBytes(), 1);
    expectSameAsBruteForce(nl, P, 0.1, "two clumps");
}

TEST(CellList, degenerateLayouts)
{
    // All particles on one horizontal line (a single row of cells), and a single particle.
    ParticleSet line;
    for (int i = 0; i < 200; ++i) line.add(std::fmod(0.001 * i * i, 1.0), 0.25, ParticleType::fluid);
    CellList cells;
    cells.sortByCell(line, 0.02);
    EXPECT_EQ(cells.nz(), 1);
    NeighbourList nl;
    nl.build(cells, line, 0.02);
    expectSameAsBruteForce(nl, line, 0.02, "line");

    ParticleSet one;
    one.add(1, 2, ParticleType::fluid);
    cells.sortByCell(one, 0.1);
    nl.build(cells, one, 0.1);
    EXPECT_EQ(nl.count(0), 0u);
}

TEST(CellList, sortByCellIsAStablePermutation)
{
    const ParticleSet original = randomParticles(2000, 7);
    ParticleSet P = original;
    CellList cells;
    cells.sortByCell(P, 0.025);
    ASSERT_EQ(P.size(), original.size());

    // A permutation: every id once, and every array moved with its particle.
    std::vector<int> seen(P.size(), 0);
    for (std::size_t k = 0; k < P.size(); ++k)
    {
        ASSERT_GE(P.id[k], 0);
        ASSERT_LT(std::size_t(P.id[k]), P.size());
        const std::size_t o = std::size_t(P.id[k]);
        ++seen[o];
        EXPECT_EQ(P.x[k], original.x[o]);
        EXPECT_EQ(P.z[k], original.z[o]);
        EXPECT_EQ(P.u[k], original.u[o]);
        EXPECT_EQ(P.w[k], original.w[o]);
        EXPECT_EQ(P.rho[k], original.rho[o]);
        EXPECT_EQ(P.mass[k], original.mass[o]);
        EXPECT_EQ(P.x0[k], original.x0[o]);
        EXPECT_EQ(P.z0[k], original.z0[o]);
        EXPECT_EQ(P.type[k], original.type[o]);
        EXPECT_EQ(P.bodyId[k], original.bodyId[o]);
    }
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));

    // Cells contiguous and in order; stable: within a cell the original order (ids rise).
    for (std::size_t k = 1; k < P.size(); ++k)
    {
        const int a = cells.cellOf(P.x[k - 1], P.z[k - 1]), b = cells.cellOf(P.x[k], P.z[k]);
        EXPECT_LE(a, b) << "slot " << k;
        if (a == b) { EXPECT_LT(P.id[k - 1], P.id[k]) << "slot " << k; }
    }
    // cellStart brackets exactly the particles of each cell.
    const int nCells = cells.nx() * cells.nz();
    EXPECT_EQ(cells.cellStart(0), 0u);
    EXPECT_EQ(cells.cellStart(nCells), std::uint32_t(P.size()));
    for (int c = 0; c < nCells; ++c)
        for (std::uint32_t k = cells.cellStart(c); k < cells.cellStart(c + 1); ++k)
            EXPECT_EQ(cells.cellOf(P.x[k], P.z[k]), c);

    // Sorting sorted particles again changes nothing (restarts rely on it).
    ParticleSet again = P;
    cells.sortByCell(again, 0.025);
    EXPECT_EQ(again.id, P.id);
}

TEST(CellList, crowdedParticlesKeepAllTheirNeighbours)
{
    // 300 particles in a clump smaller than the radius: each has 299 neighbours, several
    // times the usual count, plus a sparse background.
    ParticleSet P;
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> C(0.0, 0.004), U(0.0, 1.0);
    for (int i = 0; i < 300; ++i) P.add(0.3 + C(gen), 0.3 + C(gen), ParticleType::fluid);
    for (int i = 0; i < 500; ++i) P.add(U(gen), U(gen), ParticleType::fluid);
    CellList cells;
    cells.sortByCell(P, 0.01);
    NeighbourList nl;
    nl.build(cells, P, 0.01);
    std::uint32_t most = 0;
    std::size_t total = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        most = std::max(most, nl.count(i));
        total += nl.count(i);
    }
    EXPECT_GE(most, 299u);
    EXPECT_EQ(nl.mostNeighbours(), most);
    EXPECT_EQ(nl.pairs(), total);
    // Nothing was cut off.
    expectSameAsBruteForce(nl, P, 0.01, "crowded");
}

TEST(CellList, pileUpBeyondTheBuffersIsAnError)
{
    // 1,100 particles within a radius of each other: more neighbours than the passes'
    // buffers hold. The build must refuse (naming the particle), not cut the list.
    ParticleSet P;
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> C(0.0, 0.003);
    for (int i = 0; i < NeighbourList::maxNeighbours + 76; ++i) P.add(0.5 + C(gen), 0.5 + C(gen), ParticleType::fluid);
    CellList cells;
    cells.sortByCell(P, 0.01);
    NeighbourList nl;
    EXPECT_THROW(
        {
            try { nl.build(cells, P, 0.01); }
            catch (const std::exception& e)
            {
                EXPECT_NE(std::string(e.what()).find("neighbours within"), std::string::npos) << e.what();
                throw;
            }
        },
        std::exception);
}
