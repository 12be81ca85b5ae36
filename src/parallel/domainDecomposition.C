#include "domainDecomposition.H"

#include <cstring>

#include "migration.H"
#include "particleRecord.H"

namespace swf {

DomainDecomposition::DomainDecomposition(const Communicator& comm, double rebalanceThreshold)
    : comm_(comm), threshold_(rebalanceThreshold)
{
}

void DomainDecomposition::markOwned(std::size_t n)
{
    owned_.assign(n, 0);
    for (std::size_t i = 0; i < nOwned_; ++i) owned_[i] = 1;
}

void DomainDecomposition::distribute(ParticleSet& P)
{
    halo_.removeGhosts(P);
    slabs_ = SlabDecomposition::balanced(comm_, P.x, P.size());
    migrated_ += migrate(comm_, slabs_, P).sent;
    nOwned_ = P.size();
    markOwned(P.size());
}

void DomainDecomposition::rebuild(ParticleSet& P, double haloWidth)
{
    halo_.removeGhosts(P);
    migrated_ += migrate(comm_, slabs_, P).sent;
    if (needsRebalance(comm_, P.size(), threshold_))
    {
        slabs_ = SlabDecomposition::balanced(comm_, P.x, P.size());
        migrated_ += migrate(comm_, slabs_, P).sent;
        ++rebalances_;
    }
    nOwned_ = P.size();
    halo_.build(comm_, slabs_, P, haloWidth);
    markOwned(P.size());
}

void DomainDecomposition::reorder(const std::vector<std::uint32_t>& order)
{
    halo_.reorder(order);
    owned_.assign(order.size(), 1);
    for (std::size_t k = 0; k < halo_.nGhosts(); ++k) owned_[halo_.ghostSlot(k)] = 0;
}

ParticleSet DomainDecomposition::ownedParticles(const ParticleSet& P) const
{
    ParticleSet out;
    out.dx = P.dx;
    out.bodyNames = P.bodyNames;
    if (P.hasGhostOffsets()) out.holdGhostOffsets();
    if (P.holdsContinuityCorrectionMean) out.holdContinuityCorrectionMean();
    out.reserve(nOwned_);
    std::size_t k = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (owned(i))
        {
            out.resize(k + 1);
            ParticleRecord::of(P, i).writeTo(out, k++);
        }
    return out;
}

ParticleSet DomainDecomposition::gatherSlots(const ParticleSet& P, const std::vector<std::uint32_t>& slots) const
{
    std::vector<ParticleRecord> mine;
    mine.reserve(slots.size());
    for (auto i : slots) mine.push_back(ParticleRecord::of(P, i));
    const std::vector<ParticleRecord> all = comm_.allGather(std::span<const ParticleRecord>(mine));
    ParticleSet out;
    out.dx = P.dx;
    out.bodyNames = P.bodyNames;
    if (P.hasGhostOffsets()) out.holdGhostOffsets();
    if (P.holdsContinuityCorrectionMean) out.holdContinuityCorrectionMean();
    out.resize(all.size());
    for (std::size_t k = 0; k < all.size(); ++k) all[k].writeTo(out, k);
    return out;
}

} // namespace swf
