#pragma once
// The tank cut into one slab along x per rank, balanced by particle count.
//
// Rank r owns the particles with cut[r-1] <= x < cut[r] (the first slab reaches -inf,
// the last +inf), so every x has exactly one owner. balanced() places the cuts where
// the global count of particles to their left is k N / nRanks, from histograms of x
// summed over the ranks (MPI_Allreduce): a coarse one over [xmin, xmax] (1024 bins),
// then a fine one (256 sub-bins) inside each coarse bin that holds a cut. A cut is
// then within 1/262,144 of the tank's length of its ideal place, much closer than one
// particle spacing on any tank below 200,000 columns, so the imbalance it leaves is that of
// whole columns of particles at one x (a lattice column is never split): one column
// in the slab's count (2.5 % for 40 columns per rank).
//
// Rebalancing: imbalance() is max / mean of the owned counts. needsRebalance() says
// when it passes the threshold, by default 1.1: all ranks wait for the largest, so
// an imbalance of 1.1 costs at most 10 % of the step; a rebalance moves up to a whole
// slab's particles (once, like a few halo refreshes) and its histograms are two
// allreduces. Waves shift particles slowly (a crest carries them a fraction of a
// wavelength and back), so in a wave tank the trigger fires rarely, if ever.

#include <cstddef>
#include <limits>
#include <vector>

#include "communicator.H"

namespace swf {

class SlabDecomposition
{
public:
    static constexpr double defaultRebalanceThreshold = 1.1;

    // One slab, everything on rank 0's side: the start of a run before any balance.
    SlabDecomposition() = default;
    // nRanks - 1 ascending cuts.
    explicit SlabDecomposition(std::vector<double> cuts);

    // Cuts from the x of every rank's owned particles (collective).
    static SlabDecomposition balanced(const Communicator& comm, const std::vector<double>& x, std::size_t nOwned);
    // Equal widths over [xmin, xmax] (a reference the balanced cut is compared with).
    static SlabDecomposition uniform(double xmin, double xmax, int nRanks);

    int nSlabs() const { return int(cuts_.size()) + 1; }
    const std::vector<double>& cuts() const { return cuts_; }
    // The rank owning x: the number of cuts at or below x.
    int ownerOf(double x) const;
    double lower(int r) const { return r == 0 ? -inf : cuts_[std::size_t(r) - 1]; }
    double upper(int r) const { return r == nSlabs() - 1 ? inf : cuts_[std::size_t(r)]; }
    bool empty(int r) const { return !(lower(r) < upper(r)); }
    // Distance along x from x to slab r (0 inside it).
    double distance(int r, double x) const;

private:
    static constexpr double inf = std::numeric_limits<double>::infinity();
    std::vector<double> cuts_;
};

// max over the ranks of nOwned / its mean (1 when balanced; collective).
double imbalance(const Communicator& comm, std::size_t nOwned);
bool needsRebalance(const Communicator& comm, std::size_t nOwned,
                    double threshold = SlabDecomposition::defaultRebalanceThreshold);

} // namespace swf
