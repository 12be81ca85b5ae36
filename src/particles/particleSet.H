#pragma once
// The particles of a case: one structure of contiguous arrays.
//
// 2-D in the x-z plane (x horizontal away from the wavemaker, z up), per unit
// width; files store 3-D points (x, 0, z) so ParaView shows the tank upright.
// Every array has size(); index i is a slot, id[i] the particle's stable
// identity (slots are reordered by the neighbour search, ids never change).

#include <cstdint>
#include <string>
#include <vector>

namespace swf {

enum class ParticleType : std::uint8_t
{
    fluid = 0,      // moves with the flow
    wall = 1,       // fixed boundary particle
    body = 2        // boundary particle of a moving body (bodyId names it)
};

// 1 where a particle's type is `kind`, else 0: the factor by which a pair term takes only
// some neighbours (fluid ones, wall ones) without a branch in the loop.
inline double typeFactor(std::uint8_t type, ParticleType kind) { return type == std::uint8_t(kind) ? 1.0 : 0.0; }

struct ParticleSet
{
    std::vector<double> x, z;          // position [m]
    std::vector<double> u, w;          // velocity [m/s]
    std::vector<double> rho;           // density [kg/m^3]
    std::vector<double> p;             // pressure [Pa]
    std::vector<double> mass;          // mass per unit width [kg/m]
    std::vector<double> x0, z0;        // initial position: the energy reference of eq. 22 (z0)
                                       // and a moving body's reference pose [m]
    std::vector<std::int64_t> id;
    std::vector<std::uint8_t> type;    // ParticleType
    std::vector<std::int32_t> bodyId;  // index into bodyNames, -1 when not a body particle
    std::vector<double> ghostOffsetX, ghostOffsetZ;   // mDBC ghost node x_g - x at the reference
                                       // pose (x0, z0), 0 for fluid [m]; held only when the
                                       // wall treatment reads them (ghostOffsetField.H)

    std::vector<double> continuityCorrectionMean;   // the high-pass continuity correction's running
                                       // mean of its increment [kg/m^3/s] (gradientCorrection.H);
                                       // held only when that correction is chosen

    std::vector<std::string> bodyNames;   // name of each moving body (e.g. "flap")
    double dx = 0;                        // initial spacing [m]
    bool holdsGhostOffsets = false;
    bool holdsContinuityCorrectionMean = false;       // a flag, not the arrays' size: a rank's set may be
                                          // empty and still receive particles that carry them

    std::size_t size() const { return x.size(); }
    void resize(std::size_t n);
    void reserve(std::size_t n);
    void clear();

    // Append one particle; returns its slot. id is set to the current size.
    std::size_t add(double px, double pz, ParticleType t, std::int32_t body = -1);

    std::size_t count(ParticleType t) const;
    bool isFluid(std::size_t i) const { return type[i] == std::uint8_t(ParticleType::fluid); }

    bool hasGhostOffsets() const { return holdsGhostOffsets; }
    // From now on every particle carries a ghost offset; the present ones get 0.
    void holdGhostOffsets();
    // From now on every particle carries the continuity correction's mean (0 for the present ones).
    void holdContinuityCorrectionMean();

    // Apply a permutation: new slot k takes old slot order[k]. Every array follows.
    void reorder(const std::vector<std::uint32_t>& order);

    // Index of a body by name, -1 if absent.
    int bodyIndex(const std::string& name) const;
};

} // namespace swf
