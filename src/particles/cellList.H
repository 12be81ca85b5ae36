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

class NeighbourList
{
public:
    void build(const CellList& cells, const ParticleSet& particles, double radius);

    int stride() const { return stride_; }
    const std::uint32_t* begin(std::size_t i) const { return neighbours_.data() + i * std::size_t(stride_); }
    const std::uint32_t* end(std::size_t i) const { return begin(i) + count_[i]; }
    std::uint32_t count(std::size_t i) const { return count_[i]; }
    std::size_t size() const { return count_.size(); }
    std::size_t pairs() const;    // total directed pairs

private:
    int stride_ = 64;
    std::vector<std::uint32_t> neighbours_;
    std::vector<std::uint32_t> count_;
};

} // namespace swf
