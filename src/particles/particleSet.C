#include "particleSet.H"

#include <algorithm>

namespace swf {

namespace {
template<class T>
void permute(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& scratch)
{
    scratch.resize(a.size());
    for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = a[order[k]];
    a.swap(scratch);
}
} // namespace

void ParticleSet::resize(std::size_t n)
{
    x.resize(n); z.resize(n); u.resize(n); w.resize(n);
    rho.resize(n); p.resize(n); mass.resize(n); x0.resize(n); z0.resize(n);
    id.resize(n); type.resize(n); bodyId.resize(n, -1);
    if (hasGhostOffsets()) { ghostOffsetX.resize(n); ghostOffsetZ.resize(n); }
    if (holdsContinuityCorrectionMean) continuityCorrectionMean.resize(n, 0.0);
}

void ParticleSet::reserve(std::size_t n)
{
    x.reserve(n); z.reserve(n); u.reserve(n); w.reserve(n);
    rho.reserve(n); p.reserve(n); mass.reserve(n); x0.reserve(n); z0.reserve(n);
    id.reserve(n); type.reserve(n); bodyId.reserve(n);
}

void ParticleSet::clear()
{
    resize(0);
    bodyNames.clear();
    ghostOffsetX.clear();
    ghostOffsetZ.clear();
    holdsGhostOffsets = false;
    continuityCorrectionMean.clear();
    holdsContinuityCorrectionMean = false;
}

void ParticleSet::holdContinuityCorrectionMean()
{
    if (holdsContinuityCorrectionMean && continuityCorrectionMean.size() == size()) return;
    holdsContinuityCorrectionMean = true;
    continuityCorrectionMean.assign(size(), 0);
}

void ParticleSet::holdGhostOffsets()
{
    holdsGhostOffsets = true;
    ghostOffsetX.assign(size(), 0);
    ghostOffsetZ.assign(size(), 0);
}

std::size_t ParticleSet::add(double px, double pz, ParticleType t, std::int32_t body)
{
    const std::size_t i = size();
    x.push_back(px); z.push_back(pz); u.push_back(0); w.push_back(0);
    rho.push_back(0); p.push_back(0); mass.push_back(0); x0.push_back(px); z0.push_back(pz);
    id.push_back(std::int64_t(i)); type.push_back(std::uint8_t(t)); bodyId.push_back(body);
    if (hasGhostOffsets()) { ghostOffsetX.push_back(0); ghostOffsetZ.push_back(0); }
    if (holdsContinuityCorrectionMean) continuityCorrectionMean.push_back(0);
    return i;
}

std::size_t ParticleSet::count(ParticleType t) const
{
    return std::size_t(std::count(type.begin(), type.end(), std::uint8_t(t)));
}

void ParticleSet::reorder(const std::vector<std::uint32_t>& order)
{
    std::vector<double> sd;
    permute(x, order, sd); permute(z, order, sd); permute(u, order, sd); permute(w, order, sd);
    permute(rho, order, sd); permute(p, order, sd); permute(mass, order, sd); permute(x0, order, sd); permute(z0, order, sd);
    std::vector<std::int64_t> si; permute(id, order, si);
    std::vector<std::uint8_t> st; permute(type, order, st);
    std::vector<std::int32_t> sb; permute(bodyId, order, sb);
    if (hasGhostOffsets()) { permute(ghostOffsetX, order, sd); permute(ghostOffsetZ, order, sd); }
    if (holdsContinuityCorrectionMean) permute(continuityCorrectionMean, order, sd);
}

int ParticleSet::bodyIndex(const std::string& name) const
{
    for (std::size_t b = 0; b < bodyNames.size(); ++b)
        if (bodyNames[b] == name) return int(b);
    return -1;
}

} // namespace swf
