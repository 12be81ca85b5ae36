#include "migration.H"

#include <cstring>
#include <string>
#include <vector>

#include "error.H"
#include "particleRecord.H"

namespace swf {

MigrationStats migrate(const Communicator& comm, const SlabDecomposition& slabs, ParticleSet& P)
{
    if (slabs.nSlabs() != comm.size())
        fatal("migrate: a decomposition of " + std::to_string(slabs.nSlabs()) + " slabs for " +
              std::to_string(comm.size()) + " ranks");
    MigrationStats stats;
    std::vector<std::vector<unsigned char>> send(std::size_t(comm.size()));
    const std::size_t n = P.size();
    std::vector<std::uint32_t> stay;
    stay.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const int r = slabs.ownerOf(P.x[i]);
        if (r == comm.rank()) { stay.push_back(std::uint32_t(i)); continue; }
        const ParticleRecord rec = ParticleRecord::of(P, i);
        auto& buffer = send[std::size_t(r)];
        const std::size_t at = buffer.size();
        buffer.resize(at + sizeof rec);
        std::memcpy(buffer.data() + at, &rec, sizeof rec);
        ++stats.sent;
    }
    if (stats.sent > 0)
    {
        // Compact in place (stay is ascending, so slot stay[k] >= k is never overwritten early).
        for (std::size_t k = 0; k < stay.size(); ++k)
            if (stay[k] != k) ParticleRecord::of(P, stay[k]).writeTo(P, k);
        P.resize(stay.size());
    }

    std::vector<std::size_t> offsets;
    const std::vector<unsigned char> recv = comm.exchange(send, offsets);
    stats.received = recv.size() / sizeof(ParticleRecord);
    const std::size_t kept = P.size();
    P.resize(kept + stats.received);
    for (std::size_t k = 0; k < stats.received; ++k)
    {
        ParticleRecord rec;
        std::memcpy(&rec, recv.data() + k * sizeof rec, sizeof rec);
        rec.writeTo(P, kept + k);
    }
    return stats;
}

void broadcastSetData(const Communicator& comm, ParticleSet& P, int root)
{
    // dx, whether ghost offsets and the continuity correction's mean are held, then each
    // body name with its length.
    std::vector<unsigned char> mine;
    if (comm.rank() == root)
    {
        auto put = [&mine](const void* data, std::size_t n) {
            const auto* b = static_cast<const unsigned char*>(data);
            mine.insert(mine.end(), b, b + n);
        };
        put(&P.dx, sizeof P.dx);
        const unsigned char holds = P.hasGhostOffsets() ? 1 : 0;
        put(&holds, 1);
        const unsigned char holdsMean = P.holdsContinuityCorrectionMean ? 1 : 0;
        put(&holdsMean, 1);
        for (const auto& name : P.bodyNames)
        {
            const std::uint64_t len = name.size();
            put(&len, sizeof len);
            put(name.data(), name.size());
        }
    }
    const std::vector<unsigned char> all = comm.allGatherBytes(mine);
    if (comm.rank() == root) return;
    std::size_t at = 0;
    std::memcpy(&P.dx, all.data(), sizeof P.dx);
    at += sizeof P.dx;
    if (all[at++] && !P.hasGhostOffsets()) P.holdGhostOffsets();
    if (all[at++]) P.holdContinuityCorrectionMean();
    P.bodyNames.clear();
    while (at < all.size())
    {
        std::uint64_t len = 0;
        std::memcpy(&len, all.data() + at, sizeof len);
        at += sizeof len;
        P.bodyNames.emplace_back(reinterpret_cast<const char*>(all.data() + at), std::size_t(len));
        at += std::size_t(len);
    }
}

} // namespace swf
