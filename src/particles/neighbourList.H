#pragma once
// The neighbours of every particle within a radius, stored as small offsets.
//
// After CellList::sortByCell the particles of a row of cells are contiguous, so the
// candidates of particle i (the particles of the cells within reach of its cell) are a
// few contiguous index ranges, one per row of cells. The list keeps, for each particle,
// its cell, how many neighbours it has in each of those rows, and for each neighbour its
// offset from the start of its row's range: one byte (two when some row of the build
// spans more than 256 particles, a pile-up). For the solver's 4.3 dx radius that is
// about 70 B per particle, where an index list takes 4 B per pair (220 B at 55 pairs).
//
// The passes call gather(i, out): the neighbours of i in ascending slot order (the
// order of the cell search), decoded into a buffer of the caller's stack. Lists are
// full (i sees j and j sees i), so every pass is a parallel loop over i that writes only
// to i: no atomics, and results independent of the thread count.
//
// The list stays valid while the particles keep their slots (it is rebuilt after every
// sort); their positions may change in between (the radius includes a skin).

#include <cstdint>
#include <vector>

#include "cellList.H"
#include "particleSet.H"

namespace swf {

class NeighbourList
{
public:
    // The size of the passes' stack buffers. gather() decodes in chunks of decodeChunk
    // and may write up to decodeChunk - 1 entries past the count, so a particle may have
    // at most maxNeighbours - decodeChunk neighbours (18 times the solver's usual 55);
    // build() stops with an error beyond that.
    static constexpr int maxNeighbours = 1024;
    static constexpr int decodeChunk = 16;

    void build(const CellList& cells, const ParticleSet& particles, double radius);

    // Writes the neighbours of i to out[0 .. count) in ascending order; returns count.
    // out must hold maxNeighbours entries.
    int gather(std::size_t i, std::uint32_t* out) const;

    std::uint32_t count(std::size_t i) const;
    // Index of i's first pair among all pairs (per-pair data follows the list's order).
    std::size_t offset(std::size_t i) const { return pairStart_[i]; }
    std::size_t size() const { return cell_.size(); }
    std::size_t pairs() const { return pairs_; }               // total directed pairs
    std::uint32_t mostNeighbours() const { return most_; }
    int offsetBytes() const { return wide_ ? 2 : 1; }         // per stored neighbour
    std::size_t bytes() const;                                  // memory held

private:
    // The rows of cells within reach of cell c, [z0, z1], and the cells of each row
    // within reach, [x0, x1] (cell cz*nx + cx); forEachRow and decode share it.
    struct Reach { int z0, z1, x0, x1; };
    Reach reachOf(std::uint32_t c) const
    {
        const int cx = int(c % std::uint32_t(nx_)), cz = int(c / std::uint32_t(nx_));
        return {cz > reach_ ? cz - reach_ : 0, cz + reach_ < nz_ ? cz + reach_ : nz_ - 1,
                cx > reach_ ? cx - reach_ : 0, cx + reach_ < nx_ ? cx + reach_ : nx_ - 1};
    }
    std::size_t cellAt(int cx, int cz) const { return std::size_t(cz) * std::size_t(nx_) + std::size_t(cx); }

    // Calls row(j0, j1) for the candidate range of each row of cells within reach of
    // cell c, in ascending order of j.
    template<class Row>
    void forEachRow(std::uint32_t c, Row&& row) const
    {
        const Reach r = reachOf(c);
        for (int cz = r.z0; cz <= r.z1; ++cz) row(cellStart_[cellAt(r.x0, cz)], cellStart_[cellAt(r.x1, cz) + 1]);
    }

    template<class Offset>
    int decode(std::size_t i, const Offset* __restrict offsets, std::uint32_t* __restrict out) const
    {
        // forEachRow's ranges, over restrict pointers: Offset may be a byte type, which
        // could alias anything, and the copy loop must vectorise.
        const std::uint16_t* __restrict rowCount = rowCounts_.data() + i * std::size_t(rowsPerParticle_);
        const Offset* __restrict off = offsets + pairStart_[i];
        const std::uint32_t* __restrict start = cellStart_.data();
        const Reach r = reachOf(cell_[i]);
        int k = 0;
        for (int cz = r.z0; cz <= r.z1; ++cz)
        {
            const std::uint32_t j0 = start[cellAt(r.x0, cz)];
            const int m = *rowCount++;
            // Whole chunks, a few entries past the row's end (overwritten by the next row,
            // or beyond the count): fixed-length loops that compile to a few vector moves.
            for (int t = 0; t < m; t += decodeChunk)
                for (int u = 0; u < decodeChunk; ++u) out[k + t + u] = j0 + std::uint32_t(off[k + t + u]);
            k += m;
        }
        return k;
    }

    int nx_ = 0, nz_ = 0, reach_ = 1, rowsPerParticle_ = 3;
    bool wide_ = false;                        // two-byte offsets
    std::vector<std::uint32_t> cellStart_;     // the cell list's, at build time
    std::vector<std::uint32_t> cell_;          // cell of each particle at build time
    std::vector<std::uint32_t> pairStart_;     // particle i's offsets: [pairStart_[i], pairStart_[i+1])
    std::vector<std::uint16_t> rowCounts_;     // neighbours in each row, rowsPerParticle_ per particle
    std::vector<std::uint8_t> offsets8_;
    std::vector<std::uint16_t> offsets16_;
    std::size_t pairs_ = 0;
    std::uint32_t most_ = 0;
};

// Inlined into the driver: it is called once per particle and pass.
[[gnu::always_inline]] inline int NeighbourList::gather(std::size_t i, std::uint32_t* out) const
{
    return wide_ ? decode(i, offsets16_.data(), out) : decode(i, offsets8_.data(), out);
}

inline std::uint32_t NeighbourList::count(std::size_t i) const { return pairStart_[i + 1] - pairStart_[i]; }

} // namespace swf
