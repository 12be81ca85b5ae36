#pragma once
// Viscous term Pi_ij of the momentum equation (physics.md eq. 12), chosen in system/sphSchemes:
//
//   viscosity { type laminar; }                        // the paper preset's
//   viscosity { type laminarArtificial; alpha 0.01; }  // laminar plus Monaghan-Kos artificial
//   viscosity { type artificial; alpha 0.01; }         // artificial only
//   viscosity { type laminarWallArtificial; alpha 0.1; }  // the default preset's: artificial on fluid-wall pairs only
//   viscosity { type none; }
//
// laminar (Monaghan 2005 / Cleary, 2-D, harmonic mean of mu_i = rho_i nu):
//   Pi_ij = - 16 mu_i mu_j / (rho_i rho_j (mu_i + mu_j)) (v_ij . r_ij) / (r_ij^2 + 0.01 h^2)
//   With mu = rho nu the prefactor reduces to 16 nu / (rho_i + rho_j).
// artificial (Monaghan & Kos 1999), only for approaching pairs (v_ij . r_ij < 0):
//   Pi_ij = - alpha cbar_ij mu_ij / rhobar_ij,  mu_ij = h (v_ij . r_ij)/(r_ij^2 + 0.01 h^2)
// laminarWallArtificial: laminar between all pairs, plus the artificial term above, with c0 for
//   cbar_ij, between a fluid particle and a fixed wall particle only (the tank's walls and
//   floor, the beach; not a moving body: the flap's motion makes the wave, and the run-up
//   along its face would be damped), in the manner of DualSPHysics' ViscoBoundFactor. With
//   the dynamic boundary the walls hold the water only through the pressure, and nothing
//   resists its slip along a wall: in still water the part of the pressure term's
//   discretisation error along the side walls drives it (docs/validation.md, "Still water:
//   the walls' slip": 1.15 % of sqrt(g d) without, 0.45 % with alpha 0.1). It does not stop
//   the current up the sloping beach ("The tank at rest"). Away from the walls nothing
//   changes; a deep-water wave's orbital motion at the floor is e^(-kd) of the surface's.
// nu comes from constant/transportProperties.

#include <cmath>

namespace swf {

struct PairState
{
    double vr;        // v_ij . r_ij
    double r2;        // r_ij^2
    double rhoI, rhoJ;
    double cI, cJ;    // local sound speeds
    double wallJ = 0; // 1 when j is a fixed wall particle, else 0 (only where needsWallFlag)
};

struct NoViscosity
{
    static constexpr const char* typeName = "none";
    static constexpr bool needsSoundSpeed = false;
    static constexpr bool needsWallFlag = false;
    double Pi(const PairState&) const { return 0.0; }
};

struct LaminarViscosity
{
    static constexpr const char* typeName = "laminar";
    static constexpr bool needsSoundSpeed = false;
    static constexpr bool needsWallFlag = false;
    double nu = 1e-6, eta2 = 0;    // eta2 = 0.01 h^2

    // 16 mu_i mu_j / (rho_i rho_j (mu_i + mu_j)) with mu = rho nu equals 16 nu / (rho_i + rho_j);
    // one division per pair (a division costs as much as the rest of the term).
    double Pi(const PairState& s) const { return -16.0 * nu * s.vr / ((s.rhoI + s.rhoJ) * (s.r2 + eta2)); }
};

struct ArtificialViscosity
{
    static constexpr const char* typeName = "artificial";
    static constexpr bool needsSoundSpeed = true;
    static constexpr bool needsWallFlag = false;
    double alpha = 0.01, h = 0, eta2 = 0;

    double Pi(const PairState& s) const
    {
        const double mu = h * std::min(s.vr, 0.0) / (s.r2 + eta2);
        return -alpha * 0.5 * (s.cI + s.cJ) * mu / (0.5 * (s.rhoI + s.rhoJ));
    }
};

struct LaminarArtificialViscosity
{
    static constexpr const char* typeName = "laminarArtificial";
    static constexpr bool needsSoundSpeed = true;
    static constexpr bool needsWallFlag = false;
    LaminarViscosity laminar;
    ArtificialViscosity artificial;
    double Pi(const PairState& s) const { return laminar.Pi(s) + artificial.Pi(s); }
};

struct LaminarWallArtificialViscosity
{
    static constexpr const char* typeName = "laminarWallArtificial";
    static constexpr bool needsSoundSpeed = false;   // c0 for cbar: the densities stay within 1 % of rho0
    static constexpr bool needsWallFlag = true;
    double nu = 1e-6, eta2 = 0;
    double wallCoefficient = 0;   // 2 alpha c0 h

    // The laminar and the artificial term over one denominator, so that the pair costs one
    // division as the laminar term alone does:
    //   Pi_ij = - (16 nu v_ij.r_ij + 2 alpha c0 h wall_j min(v_ij.r_ij, 0)) / ((rho_i + rho_j)(r_ij^2 + eta^2))
    double Pi(const PairState& s) const
    {
        return -(16.0 * nu * s.vr + wallCoefficient * s.wallJ * std::min(s.vr, 0.0)) /
               ((s.rhoI + s.rhoJ) * (s.r2 + eta2));
    }
};

} // namespace swf
