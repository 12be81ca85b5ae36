// blockParticles, run as the user runs it, on small cases in temporary folders:
// particle counts worked out by hand from the rules of regions.H, the paper's flap tank
// (count, spacing, no fluid in a wall, a beach wall without gaps), and the errors of bad
// dictionaries (exit code, file and line, an existing 0/ left as it was).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "ghostOffsetField.H"
#include "particleIO.H"
#include "testTools.H"

namespace fs = std::filesystem;
using namespace swf;
using swf::test::readFile;
using swf::test::writeFile;

namespace {

// A case folder <tmp>/swfTest_<suite>_<test>_<pid>/case (not created: the tests write
// what they need), removed afterwards.
class TempCase
{
public:
    TempCase() : dir_(tmp_.root() / "case") {}
    const fs::path& dir() const { return dir_; }
    fs::path dictFile() const { return dir_ / "system" / "blockParticlesDict"; }
    void writeDict(const std::string& text) const { writeFile(dictFile(), text); }

    // Runs blockParticles -case <dir>; returns its exit code, keeps stdout and stderr.
    int run()
    {
        const fs::path out = tmp_.root() / "stdout", err = tmp_.root() / "stderr";
        const std::string cmd = std::string("'") + SWF_BLOCKPARTICLES_EXE + "' -case '" + dir_.string() + "' > '" +
                                out.string() + "' 2> '" + err.string() + "'";
        const int status = std::system(cmd.c_str());
        stdout_ = readFile(out);
        stderr_ = readFile(err);
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    // makeCase of the flap tank into this case folder.
    int makeFlapTank(const std::string& args) const
    {
        const std::string cmd = std::string("bash '") + SWF_MAKECASE_FLAPTANK + "' " + args + " -o '" + dir_.string() +
                                "' > '" + (tmp_.root() / "makeCase.log").string() + "' 2>&1";
        const int status = std::system(cmd.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    const std::string& out() const { return stdout_; }
    const std::string& err() const { return stderr_; }

private:
    swf::test::TempDir tmp_;    // declared first: dir_ is made from it
    fs::path dir_;
    std::string stdout_, stderr_;
};

// Points in square buckets of size `cell`, for nearest-point queries within one cell.
class Buckets
{
public:
    explicit Buckets(double cell) : cell_(cell) {}
    void insert(double x, double z) { map_[key(ix(x), ix(z))].push_back({x, z}); }
    // Distance to the nearest stored point within `cell` (or `cell` if none), excluding
    // the point itself (distance 0) when skipSelf.
    double nearest(double x, double z, bool skipSelf = false) const
    {
        double best = cell_ * cell_;
        for (long a = ix(x) - 1; a <= ix(x) + 1; ++a)
            for (long b = ix(z) - 1; b <= ix(z) + 1; ++b)
            {
                const auto it = map_.find(key(a, b));
                if (it == map_.end()) continue;
                for (const auto& p : it->second)
                {
                    const double d2 = (p[0] - x) * (p[0] - x) + (p[1] - z) * (p[1] - z);
                    if (skipSelf && d2 == 0) continue;
                    best = std::min(best, d2);
                }
            }
        return std::sqrt(best);
    }

private:
    double cell_;
    std::map<std::pair<long, long>, std::vector<std::array<double, 2>>> map_;
    long ix(double v) const { return long(std::floor(v / cell_)); }
    static std::pair<long, long> key(long a, long b) { return {a, b}; }
};

std::size_t countOf(const ParticleSet& P, ParticleType t) { return P.count(t); }

} // namespace

// ---------------------------------------------------------------------------------
// Counts by hand
// ---------------------------------------------------------------------------------

TEST(BlockParticles, boxCountsByHand)
{
    TempCase c;
    c.writeDict("dx 1;\n"
                "regions\n"
                "{\n"
                "    water { type fluidBox; min (0 0); max (10 5); }\n"
                "    box   { type wall; outline ((0 0) (10 0) (10 5) (0 5) (0 0)); layers 4; }\n"
                "}\n");
    ASSERT_EQ(c.run(), 0) << c.err();
    const ParticleSet P = readParticleTime(c.dir(), "0");

    // Fluid: the lattice ((i+1/2) dx, (k+1/2) dx) inside [0,10] x [0,5]: 10 x 5 = 50. None
    // is removed: the nearest wall particle (first layer, dx/2 outside) is 1 dx away, more
    // than the 0.75 dx of the removal rule.
    EXPECT_EQ(countOf(P, ParticleType::fluid), 50u);
    // Walls, from the rules of regions.H (verified against regions.C): walking the outline
    // clockwise, the right-hand side is outside the box. Each segment lays 4 rows at
    // (k+1/2) dx from it, dx apart along it, on its own lattice prolonged beyond its ends,
    // and keeps the candidates closer than 4 dx (the band) for which it is the nearest
    // segment; on a tie (the outside of a corner, where the nearest point of both segments
    // is the corner itself) the earlier segment keeps it. So:
    //   * along the sides: 4 rows x length: bottom 4 x 10, right 4 x 5, top 4 x 10, left 4 x 5 = 120;
    //   * each of the 4 convex corners: the 4 x 4 lattice points outside it that lie within
    //     4 dx of the corner, (a+1/2)^2 + (b+1/2)^2 < 16 for a, b = 0..3: 16 less the 3
    //     outermost ((3,3), (2,3), (3,2)) = 13; 4 x 13 = 52. (The missing 3 are more than
    //     5 dx from the nearest fluid particle, outside every support of 3.99 dx.)
    // Total 120 + 52 = 172.
    EXPECT_EQ(countOf(P, ParticleType::wall), 172u);
    EXPECT_EQ(countOf(P, ParticleType::body), 0u);
    EXPECT_EQ(P.size(), 222u);
    EXPECT_DOUBLE_EQ(P.dx, 1.0);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        // Everything on the one lattice anchored at the origin (regions.H).
        EXPECT_DOUBLE_EQ(P.x[i] - std::floor(P.x[i]), 0.5);
        EXPECT_DOUBLE_EQ(P.z[i] - std::floor(P.z[i]), 0.5);
        const bool insideBox = P.x[i] > 0 && P.x[i] < 10 && P.z[i] > 0 && P.z[i] < 5;
        EXPECT_EQ(insideBox, P.isFluid(i)) << "(" << P.x[i] << ", " << P.z[i] << ")";
        // Walls within the 4-layer band around the box.
        if (!P.isFluid(i))
        {
            EXPECT_TRUE(P.x[i] > -4 && P.x[i] < 14 && P.z[i] > -4 && P.z[i] < 9) << "(" << P.x[i] << ", " << P.z[i] << ")";
        }
    }
    // Ids are the generation order.
    for (std::size_t i = 0; i < P.size(); ++i) EXPECT_EQ(P.id[i], std::int64_t(i));
    EXPECT_NE(c.out().find("Smallest distance between particles 1 m = 1 dx"), std::string::npos) << c.out();
}

TEST(BlockParticles, ghostOffsetsMirrorThroughTheWallSurfaceAndTheCorner)
{
    // A tank of a floor (z = 0) and a left wall (x = 0), 4 layers, written as one outline
    // and as two regions (the floor extended under the wall, as the flap tank's). Each
    // boundary particle's ghost (0/ghostOffset, mdbcWall.H) is its mirror image through the
    // wall surface: (0, -2z) under the floor, (-2x, 0) beside the wall, and through the
    // corner point, (-2x, -2z), in the corner square; every ghost lies in the fluid's
    // quadrant, 2 (k + 1/2) dx from its particle. Fluid particles have none.
    const std::string water = "    water { type fluidBox; min (0 0); max (0.3 0.1); }\n";
    const std::string tanks[] = {
        "    tank  { type wall; outline ((0 0.15) (0 0) (0.3 0)); layers 4; }\n",
        "    floor { type wall; outline ((0 0) (0.3 0)); layers 4; extendStart yes; }\n"
        "    side  { type wall; outline ((0 0.15) (0 0)); layers 4; }\n",
    };
    const double dx = 0.01;
    for (const std::string& tank : tanks)
    {
        TempCase c;
        c.writeDict("dx 0.01;\nregions\n{\n" + water + tank + "}\n");
        ASSERT_EQ(c.run(), 0) << c.err();
        ParticleSet P = readParticleTime(c.dir(), "0");
        readGhostOffsets(c.dir() / "0" / "ghostOffset", P);
        const std::string text = readFile(c.dir() / "0" / "ghostOffset");
        EXPECT_NE(text.find("object      ghostOffset;"), std::string::npos);
        std::size_t floor = 0, side = 0, corner = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            const double x = P.x[i], z = P.z[i], gx = P.ghostOffsetX[i], gz = P.ghostOffsetZ[i];
            const std::string at = "particle at (" + std::to_string(x / dx) + ", " + std::to_string(z / dx) + ") dx";
            if (P.isFluid(i))
            {
                EXPECT_EQ(gx, 0.0) << at;
                EXPECT_EQ(gz, 0.0) << at;
                continue;
            }
            const double ex = x < 0 ? -2 * x : 0, ez = z < 0 ? -2 * z : 0;
            (x < 0 && z < 0 ? corner : x < 0 ? side : floor) += 1;
            EXPECT_NEAR(gx, ex, 1e-12) << at;
            EXPECT_NEAR(gz, ez, 1e-12) << at;
            EXPECT_GT(x + gx, 0.0) << at;
            EXPECT_GT(z + gz, 0.0) << at;
            // Twice the distance to the surface, an odd number of dx (the layers at (k + 1/2) dx).
            const double length = std::hypot(gx, gz) / dx;
            if (x >= 0 || z >= 0) { EXPECT_NEAR(length - 2 * std::floor(length / 2), 1.0, 1e-9) << at; }
        }
        EXPECT_EQ(floor, std::size_t(4 * 30)) << tank;
        EXPECT_EQ(side, std::size_t(4 * 15)) << tank;
        EXPECT_GE(corner, std::size_t(13)) << tank;    // the joint's filling (13 of the 4 x 4 in one outline)
    }
}

TEST(BlockParticles, scaleMultipliesEveryLength)
{
    // The same box with scale 0.01: the same counts, positions x 0.01, dx = 0.01 m.
    TempCase c;
    c.writeDict("scale 0.01;\ndx 1;\n"
                "regions\n"
                "{\n"
                "    water { type fluidBox; min (0 0); max (10 5); }\n"
                "    box   { type wall; outline ((0 0) (10 0) (10 5) (0 5) (0 0)); }\n"   // layers 4 by default
                "}\n");
    ASSERT_EQ(c.run(), 0) << c.err();
    const ParticleSet P = readParticleTime(c.dir(), "0");
    EXPECT_EQ(countOf(P, ParticleType::fluid), 50u);
    EXPECT_EQ(countOf(P, ParticleType::wall), 172u);
    EXPECT_DOUBLE_EQ(P.dx, 0.01);
    double xmax = -1;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.isFluid(i)) xmax = std::max(xmax, P.x[i]);
    EXPECT_NEAR(xmax, 0.095, 1e-15);    // 9.5 dx, rounded once
}

// ---------------------------------------------------------------------------------
// The paper's flap tank
// ---------------------------------------------------------------------------------

TEST(BlockParticles, paperFlapTank)
{
    TempCase c;
    ASSERT_EQ(c.makeFlapTank("0.25 -resolution 100"), 0);
    ASSERT_EQ(c.run(), 0) << c.err();
    const ParticleSet P = readParticleTime(c.dir(), "0");
    const double lambda = 0.25, dx = lambda / 100;
    EXPECT_NEAR(P.dx, dx, 1e-15);

    // physics.md §2/§6: 66 690 particles in the paper; the inferred geometry (flat 5 lambda,
    // then a 1:2.5 beach) gives 66 000-66 700. 5 % is the brief's bound: a geometry off by
    // a wavelength of channel (6 %) or a missing wall (4 layers x 800 = 5 %) leaves it.
    EXPECT_NEAR(double(P.size()), 66690.0, 0.05 * 66690);
    // The water polygon holds 6.25 lambda^2 / dx^2 = 62 500 lattice points (physics.md §6);
    // the 0.75 dx rule removes only some of the points just above the beach (about one in
    // ten of its ~320 columns would be a lot), so 1 %.
    EXPECT_NEAR(double(countOf(P, ParticleType::fluid)), 62500.0, 0.01 * 62500);
    ASSERT_EQ(P.bodyNames.size(), 1u);
    EXPECT_EQ(P.bodyNames[0], "flap");

    Buckets all(dx), boundary(dx), beachWall(dx);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        all.insert(P.x[i], P.z[i]);
        if (!P.isFluid(i)) boundary.insert(P.x[i], P.z[i]);
    }
    const double toe = 5 * lambda, slope = 0.4;
    const double tiny = 1e-9 * dx;    // positions are rounded lattice coordinates

    double minDistance = dx;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        minDistance = std::min(minDistance, all.nearest(P.x[i], P.z[i], true));
        const double x = P.x[i], z = P.z[i];
        if (P.type[i] == std::uint8_t(ParticleType::body))
        {
            // The flap: 4 layers behind x = 0, from the bottom up.
            EXPECT_EQ(P.bodyId[i], 0);
            EXPECT_TRUE(x < 0 && x > -4 * dx && z > 0) << "flap particle at (" << x / dx << ", " << z / dx << ") dx";
            continue;
        }
        if (P.type[i] == std::uint8_t(ParticleType::wall))
        {
            // Walls are below the bottom or below the beach (never in the water).
            EXPECT_TRUE(z < tiny || z < slope * (x - toe) + tiny) << "wall at (" << x / dx << ", " << z / dx << ") dx";
            continue;
        }
        // Fluid. Inside the water polygon and never in a wall: right of the flap's face and
        // above the bottom by the lattice's dx/2 (the rows sit at (k+1/2) dx), below the
        // still-water level, and strictly above the beach line z = 0.4 (x - 5 lambda).
        EXPECT_GE(x, 0.5 * dx - tiny) << "fluid at (" << x / dx << ", " << z / dx << ") dx";
        EXPECT_GE(z, 0.5 * dx - tiny) << "fluid at (" << x / dx << ", " << z / dx << ") dx";
        EXPECT_LT(z, lambda) << "fluid at (" << x / dx << ", " << z / dx << ") dx";
        const double aboveBeach = (z - slope * (x - toe)) / std::sqrt(1 + slope * slope);
        EXPECT_GT(aboveBeach, 0.0) << "fluid at (" << x / dx << ", " << z / dx << ") dx";
        // And no closer to a boundary particle than the removal rule's 0.75 dx.
        EXPECT_GE(boundary.nearest(x, z), 0.75 * dx - tiny) << "fluid at (" << x / dx << ", " << z / dx << ") dx";
    }
    // blockParticles refuses anything below dx/2; the lattices of the bottom and the beach
    // meet at the toe, where the closest pair is.
    EXPECT_GE(minDistance, 0.5 * dx);

    // The beach wall: every particle has a neighbour within 1.1 dx (the lattice's
    // nearest neighbour is 1 dx away; 10 % for the seam with the bottom's lattice).
    std::size_t beach = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == std::uint8_t(ParticleType::wall) && P.x[i] > toe)
        {
            ++beach;
            EXPECT_LT(all.nearest(P.x[i], P.z[i], true), 1.1 * dx) << "(" << P.x[i] / dx << ", " << P.z[i] / dx << ") dx";
        }
    // 4 layers along the beach's 3.23 lambda = 323 dx (and the bottom's prolongation past
    // the toe): about 1 300.
    EXPECT_GT(beach, 4u * 320u);

    // No gap in the 4 layers, from the top of the flap down to the bottom and along it up
    // the beach: every point of the band (within 4 dx of the wall surface, on the wall's
    // side; sampled every dx/10)
    // has a wall particle within 0.9 dx. On one square lattice the farthest point is a
    // cell centre, dx/sqrt 2 = 0.71 dx from its corners; at the seam where the bottom's
    // lattice meets the beach's (just past the toe) the holes are filled to 0.72 dx
    // (noHoleWhereLatticesMeet) but in the outer half row, 0.79 dx (measured). One missing
    // particle leaves its own site 1 dx from any other, so 0.9 dx catches any hole.
    auto distanceToSegment = [](double px, double pz, double ax, double az, double bx, double bz) {
        const double tx = bx - ax, tz = bz - az, l2 = tx * tx + tz * tz;
        const double s = std::clamp(((px - ax) * tx + (pz - az) * tz) / l2, 0.0, 1.0);
        return std::hypot(px - ax - s * tx, pz - az - s * tz);
    };
    double worst = 0;
    std::size_t samples = 0;
    // The flap's band, and the corner below it that extendStart seals (the square
    // -4 dx < x < 0, -4 dx < z < 0).
    for (double x = -3.95 * dx; x < 0; x += 0.1 * dx)
        for (double z = -3.95 * dx; z < 1.3 * lambda; z += 0.1 * dx)
        {
            ++samples;
            worst = std::max(worst, boundary.nearest(x, z));
        }
    // The bottom and the beach.
    for (double x = 0; x < 7.8 * lambda; x += 0.1 * dx)
        for (double z = -4 * dx; z < 0.4 * (x - toe); z += 0.1 * dx)
        {
            const bool wallSide = x <= toe ? z < 0 : z < slope * (x - toe);
            const double d = std::min(distanceToSegment(x, z, 0, 0, toe, 0),
                                      distanceToSegment(x, z, toe, 0, 8 * lambda, 1.2 * lambda));
            if (!wallSide || d >= 4 * dx) continue;
            ++samples;
            worst = std::max(worst, boundary.nearest(x, z));
        }
    EXPECT_GT(samples, 100000u);
    EXPECT_LT(worst, 0.9 * dx);
    RecordProperty("worstGapOverDx", std::to_string(worst / dx));
}

// ---------------------------------------------------------------------------------
// Joints: no hole where two lattices meet at an angle
// ---------------------------------------------------------------------------------

namespace {

// The largest distance from a point of the band of `outline` (walls on its right: the
// points on that side within 3.5 dx of it, i.e. up to its last row, and at least dx/2
// inside its two open ends; sampled every dx/10) to the nearest boundary particle.
// Where a point is nearest to a joint, its segments' normals decide the side.
double worstGap(const ParticleSet& P, const std::vector<std::array<double, 2>>& outline, double dx, std::size_t* samples)
{
    Buckets boundary(2 * dx);
    double xmin = 1e300, xmax = -1e300, zmin = 1e300, zmax = -1e300;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (!P.isFluid(i)) boundary.insert(P.x[i], P.z[i]);
    for (const auto& q : outline)
    {
        xmin = std::min(xmin, q[0] - 4 * dx); xmax = std::max(xmax, q[0] + 4 * dx);
        zmin = std::min(zmin, q[1] - 4 * dx); zmax = std::max(zmax, q[1] + 4 * dx);
    }
    double worst = 0;
    *samples = 0;
    for (double x = xmin; x < xmax; x += 0.1 * dx)
        for (double z = zmin; z < zmax; z += 0.1 * dx)
        {
            double best = 1e300, side = 0, alongFirst = 0, alongLast = 0;
            for (std::size_t s = 0; s + 1 < outline.size(); ++s)
            {
                const double ax = outline[s][0], az = outline[s][1];
                const double l = std::hypot(outline[s + 1][0] - ax, outline[s + 1][1] - az);
                const double tx = (outline[s + 1][0] - ax) / l, tz = (outline[s + 1][1] - az) / l;
                const double along = (x - ax) * tx + (z - az) * tz, c = std::clamp(along, 0.0, l);
                const double d = std::hypot(x - ax - c * tx, z - az - c * tz);
                const double off = (x - ax) * tz - (z - az) * tx;     // towards the right
                if (s == 0) alongFirst = along;
                if (s + 2 == outline.size()) alongLast = along - l;
                if (d < best - 1e-12 * dx) { best = d; side = off; }
                else if (d <= best + 1e-12 * dx) side += off;
            }
            if (!(side > 0) || best > 3.5 * dx || alongFirst < 0.5 * dx || alongLast > -0.5 * dx) continue;
            ++*samples;
            worst = std::max(worst, boundary.nearest(x, z));
        }
    return worst;
}

// The smallest and largest distance from a boundary particle to its nearest boundary neighbour.
std::array<double, 2> boundarySpacing(const ParticleSet& P, double dx)
{
    Buckets boundary(2 * dx);
    for (std::size_t i = 0; i < P.size(); ++i)
        if (!P.isFluid(i)) boundary.insert(P.x[i], P.z[i]);
    std::array<double, 2> r{1e300, 0};
    for (std::size_t i = 0; i < P.size(); ++i)
        if (!P.isFluid(i))
        {
            const double d = boundary.nearest(P.x[i], P.z[i], true);
            r = {std::min(r[0], d), std::max(r[1], d)};
        }
    return r;
}

} // namespace

// The flap tank's beach toe, a joint of one outline (the template's), the same toe made of
// two regions (a floor sealed under the slope by extendEnd), and a convex joint (a floor
// that turns down, where the two bands overlap). On one square lattice the farthest point
// is dx/sqrt 2 = 0.71 dx from a particle; where two lattices met at 21.8 deg the seam left
// points 0.80 dx from any (the toe, within 1.3 dx of the surface: the water leaked there);
// blockParticles now fills them, so every point of the bands is within 0.75 dx of a
// boundary particle, and no pair is closer than 0.7 dx or farther than the lattice's 1 dx.
TEST(BlockParticles, noHoleWhereLatticesMeet)
{
    const double dx = 0.04;
    struct Joint
    {
        const char* name;
        const char* regions;
        std::vector<std::array<double, 2>> outline;
    };
    const std::vector<Joint> joints = {
        {"toe of one outline",
         "    water { type fluidPolygon; points ((0 0) (5 0) (7.5 1) (0 1)); }\n"
         "    tank  { type wall; outline ((0 0) (5 0) (8 1.2)); layers 4; extendStart yes; }\n"
         "    flap  { type body; outline ((0 0) (0 1.3)); side left; layers 4; }\n",
         {{0, 0}, {5, 0}, {8, 1.2}}},
        {"toe of two regions",
         "    water { type fluidPolygon; points ((0 0) (5 0) (7.5 1) (0 1)); }\n"
         "    floor { type wall; outline ((0 0) (5 0)); layers 4; extendEnd yes; }\n"
         "    beach { type slope; toe (5 0); angle 21.8; length 3.2311; layers 4; }\n",
         {{0, 0}, {5, 0}, {8, 1.2}}},
        {"convex joint",
         "    water { type fluidPolygon; points ((0 0) (2 0) (4 -0.8) (4 1) (0 1)); }\n"
         "    tank  { type wall; outline ((0 0) (2 0) (4 -0.8)); layers 4; }\n",
         {{0, 0}, {2, 0}, {4, -0.8}}},
    };
    for (const Joint& j : joints)
    {
        SCOPED_TRACE(j.name);
        TempCase c;
        c.writeDict(std::string("dx 0.04;\nregions\n{\n") + j.regions + "}\n");
        ASSERT_EQ(c.run(), 0) << c.err();
        const ParticleSet P = readParticleTime(c.dir(), "0");
        ASSERT_NEAR(P.dx, dx, 1e-12);
        std::size_t samples = 0;
        const double worst = worstGap(P, j.outline, dx, &samples);
        EXPECT_GT(samples, 30000u);
        EXPECT_LT(worst, 0.75 * dx);
        const auto spacing = boundarySpacing(P, dx);
        EXPECT_GE(spacing[0], 0.7 * dx);
        EXPECT_LE(spacing[1], 1.0 * dx + 1e-9 * dx);
        RecordProperty(std::string(j.name) + " worstGapOverDx", std::to_string(worst / dx));
    }
}

// ---------------------------------------------------------------------------------
// Bad input
// ---------------------------------------------------------------------------------

namespace {

struct BadCase
{
    const char* name;
    const char* dict;
    int line;                        // where the error must point
    std::vector<std::string> words;  // and what else the message must say
};

// A valid box case to start from; each bad case breaks one thing.
const BadCase badCases[] = {
    {"missing semicolon",
     "dx 1;\n"
     "regions\n"
     "{\n"
     "    water\n"
     "    {\n"
     "        type fluidBox\n"                 // line 6
     "        min (0 0);\n"
     "        max (10 5);\n"
     "    }\n"
     "    box { type wall; outline ((0 0) (10 0) (10 5) (0 5) (0 0)); }\n"
     "}\n",
     6, {"missing ';'", "type"}},
    {"extra closing brace",
     "dx 1;\n"
     "regions\n"
     "{\n"
     "    water { type fluidBox; min (0 0); max (10 5); }\n"
     "    box { type wall; outline ((0 0) (10 0) (10 5) (0 5) (0 0)); }\n"
     "}\n"
     "}\n",                                 // line 7
     7, {"unbalanced '}'"}},
    {"missing closing brace",
     "dx 1;\n"
     "regions\n"
     "{\n"                                  // line 3: the dictionary left open
     "    water { type fluidBox; min (0 0); max (10 5); }\n"
     "    box { type wall; outline ((0 0) (10 0) (10 5) (0 5) (0 0)); }\n",
     3, {"missing '}'", "regions"}},
    {"unknown region type",
     "dx 1;\n"
     "regions\n"
     "{\n"
     "    water { type fluidBx; min (0 0); max (10 5); }\n"   // line 4
     "    box { type wall; outline ((0 0) (10 0) (10 5) (0 5) (0 0)); }\n"
     "}\n",
     4, {"'fluidBx'", "fluidBox fluidPolygon wall slope body", "did you mean 'fluidBox'"}},
    {"negative dx",
     "scale 1;\n"
     "dx -0.5;\n"                           // line 2
     "regions\n"
     "{\n"
     "    water { type fluidBox; min (0 0); max (10 5); }\n"
     "    box { type wall; outline ((0 0) (10 0) (10 5) (0 5) (0 0)); }\n"
     "}\n",
     2, {"dx", "positive"}},
    {"fluid behind a wall",
     "dx 1;\n"
     "regions\n"
     "{\n"
     "    box { type wall; outline ((0 10) (0 0) (10 0) (10 10)); }\n"
     "    water\n"
     "    {\n"
     "        type fluidBox;\n"
     "        min (0 -8);\n"                   // line 8: 8 rows below the floor, 4 of them behind its wall
     "        max (10 5);\n"
     "    }\n"
     "}\n",
     8, {"keyword 'min'", "region 'water' reaches outside the walls", "behind 'box'"}},
    {"a million layers",
     "dx 1;\n"
     "regions\n"
     "{\n"
     "    water { type fluidBox; min (0 0); max (10 5); }\n"
     "    box { type wall; outline ((0 0) (10 0) (10 5)); layers 100000000; }\n"    // line 5
     "}\n",
     5, {"keyword 'layers'", "particles (water", "bytes", "MemAvailable", "-allowLargeCase"}},
    {"fluid outside every wall",
     "dx 1;\n"
     "regions\n"
     "{\n"
     "    box { type wall; outline ((0 0) (10 0) (10 5) (0 5) (0 0)); }\n"
     "    water\n"                          // line 5
     "    {\n"
     "        type fluidBox;\n"
     "        min (30 0);\n"
     "        max (40 5);\n"
     "    }\n"
     "}\n",
     5, {"water", "outside every wall"}},
};

} // namespace

TEST(BlockParticles, badInputIsRefusedAndLeavesZeroAlone)
{
    for (const BadCase& b : badCases)
    {
        SCOPED_TRACE(b.name);
        TempCase c;
        c.writeDict(b.dict);
        // An earlier 0/ that must survive byte for byte (and nothing added beside it).
        const std::string dummy = "<VTKFile> not really: the particles of an earlier run\n";
        writeFile(c.dir() / "0" / "particles.vtp", dummy);
        const int rc = c.run();
        EXPECT_NE(rc, 0);
        const std::string where = c.dictFile().string() + ":" + std::to_string(b.line) + ":";
        EXPECT_NE(c.err().find(where), std::string::npos) << "expected " << where << " in:\n" << c.err();
        for (const auto& w : b.words) EXPECT_NE(c.err().find(w), std::string::npos) << "expected '" << w << "' in:\n" << c.err();
        EXPECT_EQ(readFile(c.dir() / "0" / "particles.vtp"), dummy);
        std::vector<std::string> entries;
        for (const auto& e : fs::directory_iterator(c.dir())) entries.push_back(e.path().filename().string());
        std::sort(entries.begin(), entries.end());
        EXPECT_EQ(entries, (std::vector<std::string>{"0", "system"}));     // no 0.tmp, no .pvd
        std::vector<std::string> zero;
        for (const auto& e : fs::directory_iterator(c.dir() / "0")) zero.push_back(e.path().filename().string());
        EXPECT_EQ(zero, (std::vector<std::string>{"particles.vtp"}));
    }
}

TEST(BlockParticles, goodInputReplacesZero)
{
    // The counterpart of the test above: a valid dictionary does replace an old 0/.
    TempCase c;
    c.writeDict(badCases[0].dict);
    std::string fixed = badCases[0].dict;
    fixed.replace(fixed.find("type fluidBox\n"), 14, "type fluidBox;\n");
    c.writeDict(fixed);
    writeFile(c.dir() / "0" / "particles.vtp", "old");
    ASSERT_EQ(c.run(), 0) << c.err();
    EXPECT_EQ(readParticleTime(c.dir(), "0").size(), 222u);
}

// A fluid top that is not a whole number of dx above z = 0: dx is adjusted so that the
// lattice fills exactly to that top (the still-water level), and blockParticles says so.
TEST(BlockParticles, dxAdjustedSoThatTheFluidFillsToItsTop)
{
    TempCase c;
    c.writeDict("dx 1;\n"
                "regions\n"
                "{\n"
                "    water { type fluidBox; min (0 0); max (10 5.3); }\n"
                "    box   { type wall; outline ((0 8) (0 0) (10 0) (10 8)); }\n"
                "}\n");
    ASSERT_EQ(c.run(), 0) << c.err();
    const ParticleSet P = readParticleTime(c.dir(), "0");
    EXPECT_NEAR(P.dx, 5.3 / 5, 1e-15);      // 5.3 rows of dx 1 -> 5 rows of 1.06
    double top = -1e300;
    std::size_t fluid = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.isFluid(i))
        {
            top = std::max(top, P.z[i] + 0.5 * P.dx);
            ++fluid;
        }
    EXPECT_NEAR(top, 5.3, 1e-12);
    EXPECT_EQ(fluid, 9u * 5u);              // columns at (i + 1/2) 1.06 < 10: 9 of them
    EXPECT_NE(c.out().find("using dx = 1.06 m (5 rows)"), std::string::npos) << c.out();
    EXPECT_NE(c.out().find("Still-water level z = 5.3 m"), std::string::npos) << c.out();
}
