#pragma once
// Modified dynamic boundary condition (mDBC; English, Dominguez, Vacondio, Crespo,
// Stansby, Lind, Chiapponi & Gomez-Gesteira 2022, "Modified dynamic boundary conditions
// (mDBC) for general-purpose smoothed particle hydrodynamics (SPH)", Comp. Part. Mech. 9):
//
//   wallTreatment { type mdbc; clampDensity no; slip noSlip; boundaryVelocity mirrored; determinantLimit 1e-3; }
//
// Each boundary particle b takes its density from the fluid at a ghost node mirrored
// across the wall surface, x_g = x_b + 2 s n (n the surface normal into the fluid, s the
// distance from b to the surface: ghostOffsetField.H; a body's offset turns with it, x_g
// being the body's motion of x0_b + offset). Over the fluid particles j within the kernel
// support of x_g, with V_j = m_j / rho_j, r_j = x_j - x_g and grad W = grad_g W(x_g - x_j),
// the first-order consistent interpolation (Liu & Liu 2006; English et al. 2022 eqs. 9-12)
//
//   [ sum V W      sum V x_j W      sum V z_j W    ] [ rho_g      ]   [ sum V rho W    ]
//   [ sum V dW/dx  sum V x_j dW/dx  sum V z_j dW/dx] [ drho/dx    ] = [ sum V rho dW/dx]
//   [ sum V dW/dz  sum V x_j dW/dz  sum V z_j dW/dz] [ drho/dz    ]   [ sum V rho dW/dz]
//
// (x_j, z_j the components of r_j) is exact for a linear density field, and
//
//   rho_b = rho_g + (x_b - x_g) . grad rho_g,     p_b = EOS(rho_b) (eq. 4).
//
// Where |det A| < determinantLimit (a thin support: a ghost near the free surface or in a
// corner) rho_b is the Shepard value sum V rho W / sum V W; where the ghost has no fluid
// within its support rho_b = rho0 (p = 0: a dry wall is at atmospheric pressure, and a
// wall wetted again starts from it rather than from a density of long ago). The boundary
// particles' density is not integrated: it is set afresh at every evaluation of the rates.
//
//   clampDensity      yes | no (default yes, as dynamic): rho_b >= rho0, a wall that never
//                     pulls the fluid; `no` lets a decelerating flap hold the water.
//   slip              noSlip (default): no velocity of the fluid's own at the wall;
//                     freeSlip: its tangential velocity kept, only the normal one stopped.
//   boundaryVelocity  the velocity v~_b that the fluid's terms see at boundary particle b,
//                     v_g = sum V v W / sum V W the fluid's velocity at the ghost node:
//                     wall (default): the continuity term sees the wall's own v_b; the
//                       viscous term v_b (noSlip, as dynamic) or, for freeSlip,
//                       v~_b = v_b + (I - 2 n n)(v_g - v_b): the fluid's tangential
//                       velocity relative to the wall, its normal part mirrored.
//                     mirrored: the continuity term (physics.md eq. 10) sees the normal part
//                       of the fluid's velocity mirrored through the wall, the tangential
//                       part the fluid's own (the free-slip ghost velocity of ghost-fluid
//                       methods' divergence, e.g. Marrone et al. 2011 delta-SPH),
//                         v^_b = v_b + (I - 2 n n)(v_g - v_b),
//                       whatever the slip; the viscous term sees v_b or v~_b as above. So
//                       for a fluid particle a approaching the wall, (v_a - v^_b) . n =
//                       2 (v_a - v_b) . n when v_g = v_a: its density, and the pressure that
//                       holds it back, rise twice as fast as with the wall's own velocity, as
//                       if the wall's side were fluid coming the other way; flow along the
//                       wall adds nothing. (The full mirror 2 v_b - v_g in the continuity,
//                       tangential part included, made still water unstable: the 20 s
//                       hydrostatic tank blew up at 2.8 s.)
//   determinantLimit  below it the Shepard value is used (default 1e-3, as DualSPHysics;
//                     det A is dimensionless and about 1 for a full support).
//
// Known limit: the wall holds the fluid's own pressure and no more, so it repels a fluid
// particle only as much as the fluid's pressure does (little near the free surface), and
// fluid gets into the layers. The flap tank at lambda/25, 13 periods, symplectic + antuono
// delta 0.1, clampDensity yes (blockParticles' lattice without holes): boundaryVelocity wall
// ran to the end, but with fluid on the flap's particle line (bodyGap -1 dx in every band)
// and 4 fluid particles behind a wall surface at the end; mirrored blew up at 4.16 s (a
// particle of the run-up at the beach's top end, density 786); mirrored with freeSlip
// lost a particle through the beach at 4.76 s. The dynamic wall (clampDensity no) ran
// with none inside and bodyGap >= -0.55 dx.
//
// The ghost node lies up to 2 layers' depth (3.5 dx for 4 layers) inside the fluid, beyond
// the boundary particle's own neighbour list: its fluid is found in the solver's cell list
// (cells of at least support + 2 x the largest displacement since the cell sort, so the
// 3 x 3 cells around the ghost's cell hold every particle within its support).

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "bodyMotion.H"
#include "cellList.H"
#include "equationOfState.H"
#include "particleSet.H"
#include "sphFields.H"
#include "wallTreatment.H"

namespace swf {

struct MdbcParameters
{
    bool clampDensity = true;
    bool freeSlip = false;
    bool mirroredVelocity = false;     // boundaryVelocity mirrored
    double determinantLimit = 1e-3;
};

// The ghost node of boundary particle i: x_i + offset for a fixed wall; for a body
// particle, the body's motion at time t of the point x0_i + offset.
struct MdbcGhostNodes
{
    const ParticleSet& P;
    const std::vector<std::unique_ptr<BodyMotion>>& bodies;
    double t = 0;

    void operator()(std::size_t i, double& xg, double& zg) const
    {
        if (P.bodyId[i] >= 0)
            for (const auto& b : bodies)
                if (b->bodyId() == P.bodyId[i])
                {
                    const BodyMotion::Kinematics k = b->kinematics(P.x0[i] + P.ghostOffsetX[i], P.z0[i] + P.ghostOffsetZ[i], t);
                    xg = k.x;
                    zg = k.z;
                    return;
                }
        xg = P.x[i] + P.ghostOffsetX[i];
        zg = P.z[i] + P.ghostOffsetZ[i];
    }
};

// Density and pressure of every boundary particle from its ghost node (ghostNode(i, xg, zg)),
// with freeSlip v~_b (f.uVisc, f.wVisc), with mirroredVelocity v^_b (f.uDiv, f.wDiv; each
// pair sized n, the fluid's own velocity for fluid particles). P must be sorted by
// `cells`, with no particle moved since by more than (cells.cellSize() - support) / 2.
// Only the boundary particles of `set` are written.
template<class Kernel, class GhostNode>
void extrapolateMdbcDensity(const Kernel& kernel, const CellList& cells, ParticleSet& P, SphFields& f,
                            const TaitEquationOfState& eos, const MdbcParameters& m, const GhostNode& ghostNode,
                            BoundarySet set = BoundarySet::all)
{
    const std::size_t n = P.size();
    const double support = kernel.support(), support2 = support * support, rTiny = 1e-12 * kernel.h;
    if (cells.cellSize() < support)
        throw std::logic_error("extrapolateMdbcDensity: cells smaller than the kernel support");
    const bool ghostVelocities = m.freeSlip || m.mirroredVelocity;
    if (m.freeSlip && (f.uVisc.size() != n || f.wVisc.size() != n))
        throw std::logic_error("extrapolateMdbcDensity: SphFields has no ghost velocities (resize it for freeSlip)");
    if (m.mirroredVelocity && (f.uDiv.size() != n || f.wDiv.size() != n))
        throw std::logic_error("extrapolateMdbcDensity: SphFields has no continuity velocities (resize it for them)");
    const int nx = cells.nx(), nz = cells.nz();
    if (nx <= 0 || nz <= 0) throw std::logic_error("extrapolateMdbcDensity: the particles were never sorted by cell");
    const std::uint32_t* __restrict cellStart = cells.cellStarts().data();
    const double* __restrict x = P.x.data();
    const double* __restrict z = P.z.data();
    const double* __restrict u = P.u.data();
    const double* __restrict w = P.w.data();
    const double* __restrict mass = P.mass.data();
    const std::uint8_t* __restrict type = P.type.data();
    double* __restrict rho = P.rho.data();
    double* __restrict p = P.p.data();
    constexpr std::uint8_t fluid = std::uint8_t(ParticleType::fluid);
    // The boundary densities are written into P.rho while the fluid's are read: they never alias.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (type[i] == fluid)
        {
            if (m.freeSlip)
            {
                f.uVisc[i] = u[i];
                f.wVisc[i] = w[i];
            }
            if (m.mirroredVelocity)
            {
                f.uDiv[i] = u[i];
                f.wDiv[i] = w[i];
            }
            continue;
        }
        if (!inBoundarySet(set, type[i])) continue;
        double xg = 0, zg = 0;
        ghostNode(i, xg, zg);
        const int c = cells.cellOf(xg, zg), cx = c % nx, cz = c / nx;
        // A: a[row][col]; b: the right-hand side; the velocity sums for freeSlip.
        double a00 = 0, a01 = 0, a02 = 0, a10 = 0, a11 = 0, a12 = 0, a20 = 0, a21 = 0, a22 = 0;
        double b0 = 0, b1 = 0, b2 = 0, su = 0, sw = 0;
        for (int row = std::max(cz - 1, 0); row <= std::min(cz + 1, nz - 1); ++row)
        {
            // The cells of a row are contiguous: one range for the three of them.
            const std::uint32_t j0 = cellStart[row * nx + std::max(cx - 1, 0)];
            const std::uint32_t j1 = cellStart[row * nx + std::min(cx + 1, nx - 1) + 1];
            for (std::uint32_t j = j0; j < j1; ++j)
            {
                if (type[j] != fluid) continue;
                const double rx = x[j] - xg, rz = z[j] - zg, r2 = rx * rx + rz * rz;
                if (r2 >= support2) continue;
                double W, F;
                kernel.evaluate(std::sqrt(r2) + rTiny, W, F);
                const double V = mass[j] / rho[j];
                const double VW = V * W, VWx = -V * F * rx, VWz = -V * F * rz;   // grad_g W = F (x_g - x_j)
                a00 += VW;  a01 += rx * VW;  a02 += rz * VW;
                a10 += VWx; a11 += rx * VWx; a12 += rz * VWx;
                a20 += VWz; a21 += rx * VWz; a22 += rz * VWz;
                b0 += rho[j] * VW;
                b1 += rho[j] * VWx;
                b2 += rho[j] * VWz;
                su += u[j] * VW;
                sw += w[j] * VW;
            }
        }
        double rhoB = eos.rho0;
        const double c0 = a11 * a22 - a12 * a21, c1 = a10 * a22 - a12 * a20, c2 = a10 * a21 - a11 * a20;
        const double det = a00 * c0 - a01 * c1 + a02 * c2;
        if (std::abs(det) >= m.determinantLimit)
        {
            // Cramer's rule.
            const double rhoG = (b0 * c0 - a01 * (b1 * a22 - a12 * b2) + a02 * (b1 * a21 - a11 * b2)) / det;
            const double dRhoDx = (a00 * (b1 * a22 - a12 * b2) - b0 * c1 + a02 * (a10 * b2 - b1 * a20)) / det;
            const double dRhoDz = (a00 * (a11 * b2 - b1 * a21) - a01 * (a10 * b2 - b1 * a20) + b0 * c2) / det;
            rhoB = rhoG + (x[i] - xg) * dRhoDx + (z[i] - zg) * dRhoDz;
        }
        else if (a00 > 0)
            rhoB = b0 / a00;
        if (m.clampDensity) rhoB = std::max(rhoB, eos.rho0);
        rho[i] = rhoB;
        p[i] = eos.pressure(rhoB);
        if (ghostVelocities)
        {
            // v_b + (I - 2 n n)(v_g - v_b); a ghost without fluid shows the wall's own velocity.
            double uv = u[i], wv = w[i];
            const double ox = xg - x[i], oz = zg - z[i], o = std::hypot(ox, oz);
            if (a00 > 0 && o > 0)
            {
                const double nx_ = ox / o, nz_ = oz / o;
                const double du = su / a00 - u[i], dw = sw / a00 - w[i], dn = du * nx_ + dw * nz_;
                uv += du - 2 * dn * nx_;
                wv += dw - 2 * dn * nz_;
            }
            if (m.freeSlip)
            {
                f.uVisc[i] = uv;
                f.wVisc[i] = wv;
            }
            if (m.mirroredVelocity)
            {
                f.uDiv[i] = uv;
                f.wDiv[i] = wv;
            }
        }
    }
}

class MdbcWall : public WallTreatment
{
public:
    explicit MdbcWall(const MdbcParameters& parameters) : m_(parameters) {}
    std::string typeName() const override { return "mdbc"; }
    bool integratesDensity() const override { return false; }
    bool ghostVelocities() const override { return m_.freeSlip; }
    bool continuitySeesGhostVelocity() const override { return m_.mirroredVelocity; }
    bool needsGhostOffsets() const override { return true; }
    std::string describe() const override;
    void apply(SphSolver& solver, BoundarySet set) const override;
    const MdbcParameters& parameters() const { return m_; }

private:
    MdbcParameters m_;
};

} // namespace swf
