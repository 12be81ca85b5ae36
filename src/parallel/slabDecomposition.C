#include "slabDecomposition.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "error.H"

namespace swf {

namespace {

constexpr int coarseBins = 1024, fineBins = 256;

// Bins of width w from x0; the last bin takes what rounding puts past the end.
struct Bins
{
    double x0, w;
    int n;
    int of(double x) const { return std::clamp(int(std::floor((x - x0) / w)), 0, n - 1); }
    double edge(int b) const { return x0 + double(b) * w; }
};

} // namespace

SlabDecomposition::SlabDecomposition(std::vector<double> cuts) : cuts_(std::move(cuts))
{
    for (std::size_t k = 0; k < cuts_.size(); ++k)
    {
        if (!std::isfinite(cuts_[k])) fatal("slab decomposition: cut " + std::to_string(k) + " is not finite");
        if (k > 0 && cuts_[k] < cuts_[k - 1])
            fatal("slab decomposition: cut " + std::to_string(k) + " (" + std::to_string(cuts_[k]) +
                  ") below the one before (" + std::to_string(cuts_[k - 1]) + ")");
    }
}

SlabDecomposition SlabDecomposition::uniform(double xmin, double xmax, int nRanks)
{
    std::vector<double> cuts;
    for (int k = 1; k < nRanks; ++k) cuts.push_back(xmin + (xmax - xmin) * double(k) / double(nRanks));
    return SlabDecomposition(std::move(cuts));
}

int SlabDecomposition::ownerOf(double x) const
{
    return int(std::upper_bound(cuts_.begin(), cuts_.end(), x) - cuts_.begin());
}

double SlabDecomposition::distance(int r, double x) const
{
    const double lo = lower(r), hi = upper(r);
    return x < lo ? lo - x : x >= hi ? x - hi : 0.0;
}

SlabDecomposition SlabDecomposition::balanced(const Communicator& comm, const std::vector<double>& x, std::size_t nOwned)
{
    const int nRanks = comm.size();
    const std::int64_t total = comm.sum(std::int64_t(nOwned));
    if (nRanks == 1) return SlabDecomposition();
    if (total == 0) return SlabDecomposition(std::vector<double>(std::size_t(nRanks) - 1, 0.0));

    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < nOwned; ++i) { lo = std::min(lo, x[i]); hi = std::max(hi, x[i]); }
    lo = comm.min(lo);
    hi = comm.max(hi);
    if (!std::isfinite(lo) || !std::isfinite(hi))
        fatal("slab decomposition: a particle position is not finite (the run has blown up)");
    if (hi == lo) return SlabDecomposition(std::vector<double>(std::size_t(nRanks) - 1, lo));

    // Coarse histogram over the whole tank; slightly wider than [lo, hi] so hi lies inside.
    const Bins coarse{lo, (hi - lo) * (1 + 1e-12) / coarseBins, coarseBins};
    std::vector<std::int64_t> count(coarseBins, 0);
    for (std::size_t i = 0; i < nOwned; ++i) ++count[std::size_t(coarse.of(x[i]))];
    comm.sum(count);

    // Target k: the first k N / nRanks particles lie left of cut k.
    std::vector<std::int64_t> target(std::size_t(nRanks) - 1);
    for (int k = 1; k < nRanks; ++k) target[std::size_t(k) - 1] = (total * k + nRanks / 2) / nRanks;

    // The coarse bin each target falls in, and the count before it.
    std::vector<int> binOf(target.size());
    std::vector<std::int64_t> before(target.size());
    {
        std::int64_t cumulative = 0;
        int b = 0;
        for (std::size_t k = 0; k < target.size(); ++k)
        {
            while (b < coarseBins - 1 && cumulative + count[std::size_t(b)] < target[k]) cumulative += count[std::size_t(b++)];
            binOf[k] = b;
            before[k] = cumulative;
        }
    }

    // Fine histogram inside each distinct coarse bin that holds a cut.
    std::vector<int> refined(binOf);
    refined.erase(std::unique(refined.begin(), refined.end()), refined.end());
    std::vector<std::int64_t> fine(refined.size() * fineBins, 0);
    for (std::size_t i = 0; i < nOwned; ++i)
    {
        const int b = coarse.of(x[i]);
        const auto it = std::lower_bound(refined.begin(), refined.end(), b);
        if (it == refined.end() || *it != b) continue;
        const Bins sub{coarse.edge(b), coarse.w / fineBins, fineBins};
        ++fine[std::size_t(it - refined.begin()) * fineBins + std::size_t(sub.of(x[i]))];
    }
    comm.sum(fine);

    // In the fine bin where the count reaches the target, the nearer of its two edges.
    std::vector<double> cuts(target.size());
    for (std::size_t k = 0; k < target.size(); ++k)
    {
        const int b = binOf[k];
        const std::size_t d = std::size_t(std::lower_bound(refined.begin(), refined.end(), b) - refined.begin());
        const Bins sub{coarse.edge(b), coarse.w / fineBins, fineBins};
        std::int64_t cumulative = before[k];
        int s = 0;
        while (s < fineBins - 1 && cumulative + fine[d * fineBins + std::size_t(s)] < target[k])
            cumulative += fine[d * fineBins + std::size_t(s++)];
        const std::int64_t below = cumulative, through = cumulative + fine[d * fineBins + std::size_t(s)];
        cuts[k] = target[k] - below <= through - target[k] ? sub.edge(s) : sub.edge(s + 1);
        if (k > 0) cuts[k] = std::max(cuts[k], cuts[k - 1]);
    }

    // Each cut midway between the particles on its two sides, the counts unchanged: no
    // particle sits next to a cut (to cross it back and forth with tiny motions, or to
    // make one more column of ghosts). Slab k's particles give the last one below cut k
    // and the first one at or above cut k-1; an empty slab gives neither, its cuts stay.
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> below(cuts.size(), -inf), above(cuts.size(), inf);
    for (std::size_t i = 0; i < nOwned; ++i)
    {
        const std::size_t k = std::size_t(std::upper_bound(cuts.begin(), cuts.end(), x[i]) - cuts.begin());
        if (k < cuts.size()) below[k] = std::max(below[k], x[i]);
        if (k > 0) above[k - 1] = std::min(above[k - 1], x[i]);
    }
    comm.max(below);
    comm.min(above);
    for (std::size_t k = 0; k < cuts.size(); ++k)
    {
        const double middle = 0.5 * (below[k] + above[k]);
        if (std::isfinite(middle) && middle > below[k]) cuts[k] = middle;
    }
    return SlabDecomposition(std::move(cuts));
}

double imbalance(const Communicator& comm, std::size_t nOwned)
{
    const std::int64_t most = comm.max(std::int64_t(nOwned));
    const std::int64_t total = comm.sum(std::int64_t(nOwned));
    return total == 0 ? 1.0 : double(most) * comm.size() / double(total);
}

bool needsRebalance(const Communicator& comm, std::size_t nOwned, double threshold)
{
    return imbalance(comm, nOwned) > threshold;
}

} // namespace swf
