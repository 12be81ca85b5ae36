#pragma once
// Tait equation of state (Batchelor 1974; Monaghan 1994), physics.md eq. 4:
//   p = B [ (rho/rho0)^gamma - 1 ],  B = rho0 c0^2 / gamma
// and its inverse and local sound speed c = c0 (rho/rho0)^((gamma-1)/2).

#include <cmath>

namespace swf {

struct TaitEquationOfState
{
    double rho0 = 1000, c0 = 1, gamma = 7, B = 1000.0 / 7.0;

    TaitEquationOfState() = default;
    TaitEquationOfState(double referenceDensity, double soundSpeed, double exponent = 7)
        : rho0(referenceDensity), c0(soundSpeed), gamma(exponent), B(referenceDensity * soundSpeed * soundSpeed / exponent) {}

    double pressure(double rho) const
    {
        const double s = rho / rho0;
        if (gamma == 7.0)
        {
            const double s2 = s * s, s3 = s2 * s;
            return B * (s3 * s3 * s - 1.0);
        }
        return B * (std::pow(s, gamma) - 1.0);
    }

    double density(double p) const { return rho0 * std::pow(p / B + 1.0, 1.0 / gamma); }

    double soundSpeed(double rho) const { return c0 * std::pow(rho / rho0, 0.5 * (gamma - 1.0)); }

    // Density of still water at depth (zSurface - z), g > 0: p = rho0 g depth.
    double hydrostaticDensity(double depth, double g) const { return density(rho0 * g * std::max(depth, 0.0)); }
};

} // namespace swf
