#pragma once
// A sparse hash grid of points for geometry work (particle generation, checks):
// insertion and "is any point within r" in O(1). Not for the solver's hot loops,
// which use the dense, cell-sorted CellList.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace swf {

class SpatialHash
{
public:
    explicit SpatialHash(double cellSize) : cell_(cellSize) {}

    void insert(double x, double z)
    {
        cells_[key(ix(x), ix(z))].push_back({x, z});
    }

    // Any stored point at a distance < r (r <= cellSize)?
    bool anyWithin(double x, double z, double r) const
    {
        const double r2 = r * r;
        return visitNear(x, z, [&](double d2) { return d2 < r2; });
    }

    // Distance to the nearest stored point, or cellSize if none is nearer.
    double nearestDistance(double x, double z) const
    {
        double best = cell_ * cell_;
        visitNear(x, z, [&](double d2) {
            best = std::min(best, d2);
            return false;
        });
        return std::sqrt(best);
    }

private:
    // visit(d2) for the squared distance of every stored point in the 3 x 3 cells around
    // (x, z), until it returns true; returns whether it did.
    template<class Visit>
    bool visitNear(double x, double z, Visit&& visit) const
    {
        const long cx = ix(x), cz = ix(z);
        for (long a = cx - 1; a <= cx + 1; ++a)
            for (long b = cz - 1; b <= cz + 1; ++b)
            {
                const auto it = cells_.find(key(a, b));
                if (it == cells_.end()) continue;
                for (const auto& p : it->second)
                {
                    const double ex = p[0] - x, ez = p[1] - z;
                    if (visit(ex * ex + ez * ez)) return true;
                }
            }
        return false;
    }

    double cell_;
    std::unordered_map<std::uint64_t, std::vector<std::array<double, 2>>> cells_;
    long ix(double v) const { return long(std::floor(v / cell_)); }
    static std::uint64_t key(long a, long b)
    {
        return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint64_t(std::uint32_t(b));
    }
};

// Smallest distance between any two of the points (brute force within neighbouring
// cells of size `cellSize`; pairs further apart than cellSize are not examined, so the
// result is min(true minimum, cellSize)).
double smallestDistance(const std::vector<double>& x, const std::vector<double>& z, double cellSize);

} // namespace swf
