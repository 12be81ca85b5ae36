#include "neighbourList.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "error.H"
#include "resizeForOverwrite.H"

namespace swf {

void NeighbourList::build(const CellList& cells, const ParticleSet& particles, double radius)
{
    const std::size_t n = particles.size();
    const double r2 = radius * radius;
    const double* x = particles.x.data();
    const double* z = particles.z.data();
    nx_ = cells.nx();
    nz_ = cells.nz();
    reach_ = int(std::ceil(radius / cells.cellSize()));
    rowsPerParticle_ = 2 * reach_ + 1;
    cellStart_.assign(cells.cellStarts().begin(), cells.cellStarts().end());
    resizeForOverwrite(cell_, n, 0.0);
    resizeForOverwrite(pairStart_, n + 1, 0.0);
    resizeForOverwrite(rowCounts_, n * std::size_t(rowsPerParticle_), 0.0);

    // Visits the neighbours of i row by row: found(row, j, j0) for each, in ascending j.
    const auto visit = [&](std::size_t i, auto&& found) {
        int row = 0;
        forEachRow(cell_[i], [&](std::uint32_t j0, std::uint32_t j1) {
            for (std::uint32_t j = j0; j < j1; ++j)
            {
                const double ex = x[i] - x[j], ez = z[i] - z[j];
                if (j != i && ex * ex + ez * ez < r2) found(row, j, j0);
            }
            ++row;
        });
    };

    // The widest candidate range of a row, over the cells that hold particles (it sets
    // the offsets' width; an empty cell's range is no particle's).
    std::uint32_t widestRow = 0;
    for (std::uint32_t c = 0; c + 1 < std::uint32_t(cellStart_.size()); ++c)
        if (cellStart_[c + 1] > cellStart_[c])
            forEachRow(c, [&](std::uint32_t j0, std::uint32_t j1) { widestRow = std::max(widestRow, j1 - j0); });

    // Count: the cell of each particle and its neighbours per row.
    std::uint32_t most = 0;
    pairStart_[0] = 0;
#pragma omp parallel for schedule(static) reduction(max : most)
    for (std::size_t i = 0; i < n; ++i)
    {
        cell_[i] = std::uint32_t(cells.cellOf(x[i], z[i]));
        std::uint16_t* rowCount = rowCounts_.data() + i * std::size_t(rowsPerParticle_);
        std::fill(rowCount, rowCount + rowsPerParticle_, std::uint16_t(0));
        std::uint32_t found = 0;
        visit(i, [&](int row, std::uint32_t, std::uint32_t) {
            ++rowCount[row];
            ++found;
        });
        pairStart_[i + 1] = found;
        most = std::max(most, found);
    }
    most_ = most;
    const std::uint32_t allowed = maxNeighbours - decodeChunk;
    if (most_ > allowed)
        for (std::size_t i = 0; i < n; ++i)
            if (pairStart_[i + 1] > allowed)
            {
                std::ostringstream msg;
                msg << "neighbour list: particle " << particles.id[i] << " at (" << x[i] << ", " << z[i] << ") has "
                    << pairStart_[i + 1] << " neighbours within " << radius << " m, more than the " << allowed
                    << " the passes allow (particles piled up: look at the last written time)";
                fatal(msg.str());
            }
    if (widestRow > 65536)
        fatal("neighbour list: a row of " + std::to_string(reach_ * 2 + 1) + " cells holds " +
              std::to_string(widestRow) + " particles, more than 65536 (particles piled up)");

    std::uint64_t total = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        total += pairStart_[i + 1];
        if (total > std::numeric_limits<std::uint32_t>::max())
            fatal("neighbour list: more than 2^32 pairs (" + std::to_string(n) + " particles)");
        pairStart_[i + 1] = std::uint32_t(total);
    }
    pairs_ = total;

    // Fill: each neighbour's offset from the start of its row's range.
    wide_ = widestRow > 256;
    const auto fill = [&](auto& offsets) {
        using Offset = typename std::decay_t<decltype(offsets)>::value_type;
        // decodeChunk entries of padding: gather() reads whole chunks.
        resizeForOverwrite(offsets, total + decodeChunk);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
        {
            Offset* out = offsets.data() + pairStart_[i];
            visit(i, [&](int, std::uint32_t j, std::uint32_t j0) { *out++ = Offset(j - j0); });
        }
    };
    if (wide_)
    {
        std::vector<std::uint8_t>().swap(offsets8_);
        fill(offsets16_);
    }
    else
    {
        std::vector<std::uint16_t>().swap(offsets16_);
        fill(offsets8_);
    }
}

std::size_t NeighbourList::bytes() const
{
    return (cellStart_.capacity() + cell_.capacity() + pairStart_.capacity()) * sizeof(std::uint32_t) +
           (rowCounts_.capacity() + offsets16_.capacity()) * sizeof(std::uint16_t) + offsets8_.capacity();
}

} // namespace swf
