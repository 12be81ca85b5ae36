#pragma once
// Ghost copies of the other ranks' particles near this rank's slab.
//
// build() appends to the owned particles a copy of every particle of another rank
// whose x lies within haloWidth of this rank's slab (distance < haloWidth), with every
// field, and remembers which owned particles went where. A pair i-j of the
// neighbour search with |r_ij| < radius has |x_i - x_j| < radius, so haloWidth =
// kernel support + neighbour-list skin gives every owned particle all its neighbours.
// Slabs narrower than haloWidth are fine: the ghosts then come from several ranks.
//
// refresh() sends the owned particles' new state (x, z, u, w, rho, p, mass) to their
// ghosts, in place, without searching again: only point-to-point messages between the
// ranks that share ghosts (two per rank for slabs wider than the halo).
// refreshFields() does the same for arrays the step derives (volumes, filtered densities).
//
// Slots: after build() the ghosts are slots [nOwned, nOwned + nGhosts), in order of
// owner rank, then of owner slot. A cell sort of the whole set (P.reorder(order)) is
// followed with reorder(order), which keeps the send and receive slots right; the
// ghosts may then lie anywhere, and removeGhosts() finds them.
//
// Usage, around one neighbour search:
//     halo.removeGhosts(P);
//     migrate(comm, slabs, P);
//     halo.build(comm, slabs, P, support + skin);
//     ... neighbour search over P.size() slots, passes over the halo.nOwned() owned ones
//     ... between stages: halo.refresh(comm, P);

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <span>
#include <vector>

#include "communicator.H"
#include "particleSet.H"
#include "slabDecomposition.H"

namespace swf {

class Halo
{
public:
    // Every particle of P must be owned here (no ghosts yet). Collective.
    void build(const Communicator& comm, const SlabDecomposition& slabs, ParticleSet& P, double haloWidth);

    // Ghosts get their owners' current x, z, u, w, rho, p, mass.
    void refresh(const Communicator& comm, ParticleSet& P) const;
    // Ghosts get their owners' values of arrays indexed by slot (each of size P.size()).
    void refreshFields(const Communicator& comm, std::initializer_list<std::vector<double>*> fields) const;

    // Follows P.reorder(order): new slot k holds old slot order[k].
    void reorder(const std::vector<std::uint32_t>& order);
    // Drops the ghosts from P, keeping the owned particles in their order; the halo is then
    // empty. Does nothing before the first build().
    void removeGhosts(ParticleSet& P);

    std::size_t nOwned() const { return nOwned_; }
    std::size_t nGhosts() const { return ghostSlot_.size(); }
    std::size_t nSent() const { return sendSlot_.size(); }
    double width() const { return width_; }
    // Ghost k: its slot here, its owner's rank and the slot it had there at build().
    std::uint32_t ghostSlot(std::size_t k) const { return ghostSlot_[k]; }
    int ghostOwnerRank(std::size_t k) const { return ghostOwnerRank_[k]; }
    std::uint32_t ghostOwnerIndex(std::size_t k) const { return ghostOwnerIndex_[k]; }
    // Bytes this rank sends per refresh() (its ghosts' copies on other ranks).
    std::size_t bytesPerRefresh() const;

private:
    // Packs bytesPer bytes per particle: pack(slot, out) on the sending side,
    // unpack(slot, in) on the receiving side.
    template<class Pack, class Unpack>
    void exchangeState(const Communicator& comm, std::size_t bytesPer, Pack&& pack, Unpack&& unpack) const;

    bool built_ = false;
    std::size_t nOwned_ = 0;
    double width_ = 0;
    // Per neighbour rank: sendSlot_[sendStart_[k] .. sendStart_[k+1]) go to sendRanks_[k].
    std::vector<int> sendRanks_, recvRanks_;
    std::vector<std::size_t> sendStart_{0}, recvStart_{0};
    std::vector<std::uint32_t> sendSlot_, ghostSlot_;
    std::vector<int> ghostOwnerRank_;
    std::vector<std::uint32_t> ghostOwnerIndex_;
    mutable std::vector<unsigned char> sendBuffer_, recvBuffer_;
};

template<class Pack, class Unpack>
void Halo::exchangeState(const Communicator& comm, std::size_t bytesPer, Pack&& pack, Unpack&& unpack) const
{
    sendBuffer_.resize(sendSlot_.size() * bytesPer);
    recvBuffer_.resize(ghostSlot_.size() * bytesPer);
    for (std::size_t k = 0; k < sendSlot_.size(); ++k) pack(sendSlot_[k], sendBuffer_.data() + k * bytesPer);
    std::vector<std::span<const unsigned char>> send;
    std::vector<std::span<unsigned char>> recv;
    for (std::size_t k = 0; k < sendRanks_.size(); ++k)
        send.emplace_back(sendBuffer_.data() + sendStart_[k] * bytesPer, (sendStart_[k + 1] - sendStart_[k]) * bytesPer);
    for (std::size_t k = 0; k < recvRanks_.size(); ++k)
        recv.emplace_back(recvBuffer_.data() + recvStart_[k] * bytesPer, (recvStart_[k + 1] - recvStart_[k]) * bytesPer);
    comm.exchangeKnown(sendRanks_, send, recvRanks_, recv);
    for (std::size_t k = 0; k < ghostSlot_.size(); ++k) unpack(ghostSlot_[k], recvBuffer_.data() + k * bytesPer);
}

} // namespace swf
