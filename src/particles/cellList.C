#include "cellList.H"

#include <algorithm>
#include <cmath>
#include <limits>

#include "error.H"

namespace swf {

int CellList::cellOf(double x, double z) const
{
    const int cx = std::clamp(int((x - x0_) / cellSize_), 0, nx_ - 1);
    const int cz = std::clamp(int((z - z0_) / cellSize_), 0, nz_ - 1);
    return cz * nx_ + cx;
}

void CellList::sortByCell(ParticleSet& particles, double cellSize)
{
    const std::size_t n = particles.size();
    cellSize_ = cellSize;
    double xmin = std::numeric_limits<double>::max(), xmax = -xmin, zmin = xmin, zmax = -xmin;
    for (std::size_t i = 0; i < n; ++i)
    {
        xmin = std::min(xmin, particles.x[i]); xmax = std::max(xmax, particles.x[i]);
        zmin = std::min(zmin, particles.z[i]); zmax = std::max(zmax, particles.z[i]);
    }
    x0_ = xmin - 0.5 * cellSize;
    z0_ = zmin - 0.5 * cellSize;
    const double cellsX = std::floor((xmax - x0_) / cellSize) + 1, cellsZ = std::floor((zmax - z0_) / cellSize) + 1;
    if (!(cellsX * cellsZ < 2e8))
        fatal("cell list: the particles span " + std::to_string(xmax - xmin) + " x " + std::to_string(zmax - zmin) +
              " m, too many cells of " + std::to_string(cellSize) + " m (particles far outside the domain?)");
    nx_ = int(cellsX);
    nz_ = int(cellsZ);
    const std::size_t nCells = std::size_t(nx_) * std::size_t(nz_);

    cellIndex_.resize(n);
    cellStart_.assign(nCells + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        cellIndex_[i] = std::uint32_t(cellOf(particles.x[i], particles.z[i]));
        ++cellStart_[cellIndex_[i] + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c) cellStart_[c + 1] += cellStart_[c];

    // Stable counting sort.
    order_.resize(n);
    std::vector<std::uint32_t> next(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[next[cellIndex_[i]]++] = std::uint32_t(i);
    particles.reorder(order_);
}

} // namespace swf
