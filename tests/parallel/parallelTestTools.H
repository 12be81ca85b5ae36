#pragma once
// A small tank whose every particle is known on every rank: the reference that the
// distributed set is compared with after each decomposition, migration and exchange.

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "communicator.H"
#include "particleSet.H"
#include "slabDecomposition.H"

namespace swf::test {

constexpr double dx = 0.01;

// A 2 m flume 0.3 m deep on dx = 0.01 m: columns at (i + 1/2) dx, a wall particle under
// each, a flap (body particles) in the first three columns, and a beach from x = 1.2 m
// up to z = 0.28 m at x = 2 m. Column heights fall from 30 to 2 along the beach, so
// equal-width slabs are far from balanced. 5,040 particles; slot k has id k.
inline ParticleSet referenceTank()
{
    ParticleSet P;
    P.dx = dx;
    P.bodyNames = {"flap"};
    for (int i = 0; i < 200; ++i)
    {
        const double x = (i + 0.5) * dx;
        const double bottom = x < 1.2 ? 0.0 : 0.35 * (x - 1.2);
        P.add(x, bottom - 0.5 * dx, ParticleType::wall);
        for (int k = int(std::ceil(bottom / dx - 1e-9)); (k + 0.5) * dx < 0.3; ++k)
            P.add(x, (k + 0.5) * dx, i < 3 ? ParticleType::body : ParticleType::fluid, i < 3 ? 0 : -1);
    }
    // State from the id, distinct in every field.
    for (std::size_t k = 0; k < P.size(); ++k)
    {
        const double id = double(P.id[k]);
        P.u[k] = 0.001 * id - 1.0;
        P.w[k] = std::sin(id);
        P.rho[k] = 1000.0 + 0.01 * id;
        P.p[k] = 3.0 * id + 0.5;
        P.mass[k] = 0.1 + 1e-5 * id;
        P.x0[k] = P.x[k] + 0.25 * dx;
        P.z0[k] = P.z[k] - 0.25 * dx;
    }
    return P;
}

enum class Start { roundRobin, onMaster };

// This rank's share of the reference before any decomposition: every size()-th
// particle, or all of them on rank 0 (a set read by one rank).
inline ParticleSet scatter(const ParticleSet& ref, const Communicator& comm, Start start)
{
    ParticleSet P;
    if (start == Start::roundRobin) { P.dx = ref.dx; P.bodyNames = ref.bodyNames; }
    else if (!comm.master()) return P;
    else { P = ref; return P; }
    for (std::size_t k = 0; k < ref.size(); ++k)
    {
        if (int(k % std::size_t(comm.size())) != comm.rank()) continue;
        const std::size_t i = P.size();
        P.resize(i + 1);
        P.x[i] = ref.x[k]; P.z[i] = ref.z[k]; P.u[i] = ref.u[k]; P.w[i] = ref.w[k];
        P.rho[i] = ref.rho[k]; P.p[i] = ref.p[k]; P.mass[i] = ref.mass[k];
        P.x0[i] = ref.x0[k]; P.z0[i] = ref.z0[k];
        P.id[i] = ref.id[k]; P.type[i] = ref.type[k]; P.bodyId[i] = ref.bodyId[k];
    }
    return P;
}

// "" when slot i of P is, field for field, bit for bit, the reference particle of its id;
// else the first field that differs.
inline std::string difference(const ParticleSet& P, std::size_t i, const ParticleSet& ref)
{
    const std::int64_t id = P.id[i];
    if (id < 0 || std::size_t(id) >= ref.size()) return "id " + std::to_string(id) + " is not in the tank";
    const std::size_t k = std::size_t(id);
    std::ostringstream s;
    s.precision(17);
    auto field = [&](const char* name, double a, double b) {
        if (s.tellp() == 0 && !(a == b)) s << "particle " << id << ": " << name << " " << a << " instead of " << b;
    };
    field("x", P.x[i], ref.x[k]); field("z", P.z[i], ref.z[k]);
    field("u", P.u[i], ref.u[k]); field("w", P.w[i], ref.w[k]);
    field("rho", P.rho[i], ref.rho[k]); field("p", P.p[i], ref.p[k]); field("mass", P.mass[i], ref.mass[k]);
    field("x0", P.x0[i], ref.x0[k]); field("z0", P.z0[i], ref.z0[k]);
    field("type", P.type[i], ref.type[k]); field("bodyId", P.bodyId[i], ref.bodyId[k]);
    return s.str();
}

// Particles per slab of the reference, counted here without any communication.
inline std::vector<std::size_t> countPerSlab(const ParticleSet& ref, const SlabDecomposition& slabs)
{
    std::vector<std::size_t> n(std::size_t(slabs.nSlabs()), 0);
    for (std::size_t k = 0; k < ref.size(); ++k) ++n[std::size_t(slabs.ownerOf(ref.x[k]))];
    return n;
}

inline double imbalanceOf(const std::vector<std::size_t>& counts)
{
    std::size_t most = 0, total = 0;
    for (auto c : counts) { most = std::max(most, c); total += c; }
    return double(most) * double(counts.size()) / double(total);
}

} // namespace swf::test
