#pragma once
// Cell-linked list over cell-sorted particles, and the neighbour list built from it.
//
// sortByCell() reorders the ParticleSet so that the particles of a cell are contiguous
// (a stable counting sort: equal input gives equal order, which restarts rely on).
// NeighbourList then holds, for each particle, every other particle within `radius`,
// in a fixed-stride table: particle i's neighbours are
//     neighbours[i*stride .. i*stride + count[i]).
// Lists are full (i sees j and j sees i), so every pass is a parallel loop over i
// that writes only to i: no atomics, and results independent of the thread count.

#include <cstdint>
#include <vector>

#include "particleSet.H"

namespace swf {

class CellList
{
public:
    // Sort `particles` by cells of size `cellSize` over their current bounding box.
    void sortByCell(ParticleSet& particles, double cellSize);

    int nx() const { return nx_; }
    int nz() const { return nz_; }
    double cellSize() const { return cellSize_; }
    double x0() const { return x0_; }
    double z0() const { return z0_; }
    // Particles of cell (cx, cz): [cellStart(c), cellStart(c+1)), c = cz*nx + cx.
    std::uint32_t cellStart(int c) const { return cellStart_[std::size_t(c)]; }
    int cellOf(double x, double z) const;

private:
    double cellSize_ = 0, x0_ = 0, z0_ = 0;
    int nx_ = 0, nz_ = 0;
    std::vector<std::uint32_t> cellStart_;
    std::vector<std::uint32_t> cellIndex_, order_;
};

// The neighbours of every particle within a radius, in compressed rows (CSR): the
// neighbours of i are entries offset(i) .. offset(i + 1) - 1 of one array, so the list
// holds exactly the pairs found (no padding to the most crowded particle) and per-pair
// data of the passes (the cached kernel gradient factor) uses the same index.
class NeighbourList
{
public:
    void build(const CellList& cells, const ParticleSet& particles, double radius);

    std::size_t offset(std::size_t i) const { return offsets_[i]; }
    const std::uint32_t* begin(std::size_t i) const { return neighbours_.data() + offsets_[i]; }
    const std::uint32_t* end(std::size_t i) const { return neighbours_.data() + offsets_[i + 1]; }
    std::uint32_t count(std::size_t i) const { return std::uint32_t(offsets_[i + 1] - offsets_[i]); }
    std::size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
    std::size_t pairs() const { return offsets_.empty() ? 0 : offsets_.back(); }    // total directed pairs

private:
    std::vector<std::uint32_t> neighbours_;
    std::vector<std::size_t> offsets_;
};

} // namespace swf
