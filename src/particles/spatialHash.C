#include "spatialHash.H"

#include <algorithm>

namespace swf {

double smallestDistance(const std::vector<double>& x, const std::vector<double>& z, double cellSize)
{
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
    auto ix = [&](double v) { return long(std::floor(v / cellSize)); };
    auto key = [](long a, long b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint64_t(std::uint32_t(b)); };
    for (std::uint32_t i = 0; i < x.size(); ++i) cells[key(ix(x[i]), ix(z[i]))].push_back(i);
    double best2 = cellSize * cellSize;
    for (std::uint32_t i = 0; i < x.size(); ++i)
    {
        const long cx = ix(x[i]), cz = ix(z[i]);
        for (long a = cx - 1; a <= cx + 1; ++a)
            for (long b = cz - 1; b <= cz + 1; ++b)
            {
                const auto it = cells.find(key(a, b));
                if (it == cells.end()) continue;
                for (std::uint32_t j : it->second)
                {
                    if (j <= i) continue;
                    const double ex = x[j] - x[i], ez = z[j] - z[i];
                    best2 = std::min(best2, ex * ex + ez * ez);
                }
            }
    }
    return std::sqrt(best2);
}

} // namespace swf
