#include "halo.H"

#include <string>

#include "error.H"
#include "particleRecord.H"

namespace swf {

namespace {

// A ghost as built: the particle, and its slot on the owner.
struct GhostRecord
{
    ParticleRecord particle;
    std::uint64_t ownerSlot;
};

} // namespace

void Halo::build(const Communicator& comm, const SlabDecomposition& slabs, ParticleSet& P, double haloWidth)
{
    if (slabs.nSlabs() != comm.size())
        fatal("halo: a decomposition of " + std::to_string(slabs.nSlabs()) + " slabs for " +
              std::to_string(comm.size()) + " ranks");
    if (!(haloWidth > 0)) fatal("halo: the halo width must be positive, not " + std::to_string(haloWidth));
    const int me = comm.rank();
    if (built_) fatal("halo: build() twice: removeGhosts() first");
    built_ = true;
    nOwned_ = P.size();
    width_ = haloWidth;

    // Which owned particles each other rank needs: those within haloWidth of its slab.
    std::vector<std::vector<std::uint32_t>> lists(std::size_t(comm.size()));
    for (std::size_t i = 0; i < nOwned_; ++i)
    {
        const double x = P.x[i];
        const int r0 = slabs.ownerOf(x - haloWidth), r1 = slabs.ownerOf(x + haloWidth);
        for (int r = r0; r <= r1; ++r)
            if (r != me && !slabs.empty(r) && slabs.distance(r, x) < haloWidth) lists[std::size_t(r)].push_back(std::uint32_t(i));
    }

    std::vector<std::vector<unsigned char>> send(std::size_t(comm.size()));
    sendRanks_.clear(); sendSlot_.clear(); sendStart_.assign(1, 0);
    for (int r = 0; r < comm.size(); ++r)
    {
        const auto& list = lists[std::size_t(r)];
        if (list.empty()) continue;
        auto& buffer = send[std::size_t(r)];
        buffer.resize(list.size() * sizeof(GhostRecord));
        for (std::size_t k = 0; k < list.size(); ++k)
        {
            const GhostRecord g{ParticleRecord::of(P, list[k]), list[k]};
            std::memcpy(buffer.data() + k * sizeof g, &g, sizeof g);
        }
        sendRanks_.push_back(r);
        sendSlot_.insert(sendSlot_.end(), list.begin(), list.end());
        sendStart_.push_back(sendSlot_.size());
    }

    std::vector<std::size_t> offsets;
    const std::vector<unsigned char> recv = comm.exchange(send, offsets);
    const std::size_t nGhosts = recv.size() / sizeof(GhostRecord);
    recvRanks_.clear(); recvStart_.assign(1, 0);
    ghostSlot_.resize(nGhosts); ghostOwnerRank_.resize(nGhosts); ghostOwnerIndex_.resize(nGhosts);
    P.resize(nOwned_ + nGhosts);
    for (int r = 0; r < comm.size(); ++r)
    {
        const std::size_t g0 = offsets[std::size_t(r)] / sizeof(GhostRecord), g1 = offsets[std::size_t(r) + 1] / sizeof(GhostRecord);
        if (g1 == g0) continue;
        recvRanks_.push_back(r);
        recvStart_.push_back(g1);
        for (std::size_t k = g0; k < g1; ++k)
        {
            GhostRecord g;
            std::memcpy(&g, recv.data() + k * sizeof g, sizeof g);
            g.particle.writeTo(P, nOwned_ + k);
            ghostSlot_[k] = std::uint32_t(nOwned_ + k);
            ghostOwnerRank_[k] = r;
            ghostOwnerIndex_[k] = std::uint32_t(g.ownerSlot);
        }
    }
}

void Halo::refresh(const Communicator& comm, ParticleSet& P) const
{
    exchangeState(
        comm, sizeof(GhostState),
        [&P](std::uint32_t i, unsigned char* out) {
            const GhostState s = GhostState::of(P, i);
            std::memcpy(out, &s, sizeof s);
        },
        [&P](std::uint32_t i, const unsigned char* in) {
            GhostState s;
            std::memcpy(&s, in, sizeof s);
            s.writeTo(P, i);
        });
}

void Halo::refreshFields(const Communicator& comm, std::initializer_list<std::vector<double>*> fields) const
{
    const std::size_t n = nOwned_ + nGhosts();
    for (const auto* f : fields)
        if (f->size() < n)
            fatal("halo: a field of " + std::to_string(f->size()) + " entries for " + std::to_string(n) + " slots");
    exchangeState(
        comm, fields.size() * sizeof(double),
        [&fields](std::uint32_t i, unsigned char* out) {
            for (const auto* f : fields) { std::memcpy(out, f->data() + i, sizeof(double)); out += sizeof(double); }
        },
        [&fields](std::uint32_t i, const unsigned char* in) {
            for (auto* f : fields) { std::memcpy(f->data() + i, in, sizeof(double)); in += sizeof(double); }
        });
}

void Halo::reorder(const std::vector<std::uint32_t>& order)
{
    if (order.size() != nOwned_ + nGhosts())
        fatal("halo: a reorder of " + std::to_string(order.size()) + " slots for " + std::to_string(nOwned_ + nGhosts()));
    std::vector<std::uint32_t> newSlot(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) newSlot[order[k]] = std::uint32_t(k);
    for (auto& s : sendSlot_) s = newSlot[s];
    for (auto& s : ghostSlot_) s = newSlot[s];
}

void Halo::removeGhosts(ParticleSet& P)
{
    if (!built_) return;
    if (P.size() != nOwned_ + nGhosts())
        fatal("halo: " + std::to_string(P.size()) + " particles where the halo has " +
              std::to_string(nOwned_) + " owned and " + std::to_string(nGhosts()) + " ghosts");
    bool atEnd = true;
    for (auto s : ghostSlot_) atEnd = atEnd && s >= nOwned_;
    if (!atEnd)
    {
        // Owned first, in their order, then the ghosts.
        std::vector<std::uint8_t> ghost(P.size(), 0);
        for (auto s : ghostSlot_) ghost[s] = 1;
        std::vector<std::uint32_t> order;
        order.reserve(P.size());
        for (std::size_t i = 0; i < P.size(); ++i) if (!ghost[i]) order.push_back(std::uint32_t(i));
        for (std::size_t i = 0; i < P.size(); ++i) if (ghost[i]) order.push_back(std::uint32_t(i));
        P.reorder(order);
    }
    P.resize(nOwned_);
    built_ = false;
    sendRanks_.clear(); recvRanks_.clear(); sendStart_.assign(1, 0); recvStart_.assign(1, 0);
    sendSlot_.clear(); ghostSlot_.clear(); ghostOwnerRank_.clear(); ghostOwnerIndex_.clear();
}

std::size_t Halo::bytesPerRefresh() const { return sendSlot_.size() * sizeof(GhostState); }

} // namespace swf
