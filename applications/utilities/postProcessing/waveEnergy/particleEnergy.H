#pragma once
// Wave energy per unit surface area from the particles (physics.md eq. 22):
//
//   E_SPH = (1/lambda) sum_{fluid i, |x_i - x_g| <= lambda/2} [ 1/2 m_i |v_i|^2 + m_i g (z_i - z0_i) ]
//
// m_i per unit width [kg/m], so E is in J/m^2 and compares with rho g H^2/8. The
// potential-energy reference z0_i is the particle's initial height (the still, settled
// tank), stored in every particles.vtp; the kinetic part uses the written velocity.

#include <cstddef>

#include "particleSet.H"

namespace swf {

struct ParticleEnergy
{
    double kinetic = 0;      // (1/lambda) sum 1/2 m |v|^2  [J/m^2]
    double potential = 0;    // (1/lambda) sum m g (z - z0) [J/m^2]
    std::size_t count = 0;   // fluid particles in the window
    double total() const { return kinetic + potential; }
};

ParticleEnergy particleEnergy(const ParticleSet& particles, double xGauge, double wavelength, double g);

} // namespace swf
