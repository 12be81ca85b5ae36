#pragma once
// Smoothing kernels in 2-D, chosen in system/sphSchemes:   kernel quintic;  (or wendlandC2)
//
// Each kernel is a small value type used as a compile-time policy of the pair loops:
//   W(r)          kernel value
//   gradFactor(r) (dW/dr)/r, so that grad_i W_ij = gradFactor(r_ij) * (r_i - r_j)
//   support()     radius beyond which W = 0
// Both are written without branches (max(., 0) powers), so the pair loops vectorise.

#include <algorithm>
#include <cmath>

namespace swf {

// Morris, Fox & Zhu (1997) quintic spline, support 3h, alpha_d = 7/(478 pi h^2)
// (physics.md eq. 9).
struct QuinticKernel
{
    static constexpr const char* typeName = "quintic";
    static constexpr double supportRadiusOverH = 3.0;

    double h = 0, invH = 0, alphaD = 0;

    explicit QuinticKernel(double smoothingLength = 1.0)
        : h(smoothingLength), invH(1.0 / smoothingLength), alphaD(7.0 / (478.0 * M_PI * h * h)) {}

    double support() const { return 3.0 * h; }

    double W(double r) const
    {
        const double q = r * invH;
        const double a = std::max(3.0 - q, 0.0), b = std::max(2.0 - q, 0.0), c = std::max(1.0 - q, 0.0);
        const double a2 = a * a, b2 = b * b, c2 = c * c;
        return alphaD * (a2 * a2 * a - 6.0 * b2 * b2 * b + 15.0 * c2 * c2 * c);
    }

    double gradFactor(double r) const
    {
        const double q = r * invH;
        const double a = std::max(3.0 - q, 0.0), b = std::max(2.0 - q, 0.0), c = std::max(1.0 - q, 0.0);
        const double a2 = a * a, b2 = b * b, c2 = c * c;
        const double dWdq = -5.0 * a2 * a2 + 30.0 * b2 * b2 - 75.0 * c2 * c2;
        // r > 0 always for neighbours; the self term never enters a gradient sum.
        return alphaD * invH * dWdq / r;
    }

    // W and gradFactor together, sharing the powers (the kernel-sum pass needs both).
    void evaluate(double r, double& Wr, double& F) const
    {
        const double q = r * invH;
        const double a = std::max(3.0 - q, 0.0), b = std::max(2.0 - q, 0.0), c = std::max(1.0 - q, 0.0);
        const double a2 = a * a, b2 = b * b, c2 = c * c;
        const double a4 = a2 * a2, b4 = b2 * b2, c4 = c2 * c2;
        Wr = alphaD * (a4 * a - 6.0 * b4 * b + 15.0 * c4 * c);
        F = alphaD * invH * (-5.0 * a4 + 30.0 * b4 - 75.0 * c4) / r;
    }
};

// Wendland (1995) C2 kernel in 2-D, support 2h, alpha_d = 7/(4 pi h^2)
// (as in DualSPHysics; Dehnen & Aly 2012 for its stability against pairing).
struct WendlandC2Kernel
{
    static constexpr const char* typeName = "wendlandC2";
    static constexpr double supportRadiusOverH = 2.0;

    double h = 0, invH = 0, alphaD = 0;

    explicit WendlandC2Kernel(double smoothingLength = 1.0)
        : h(smoothingLength), invH(1.0 / smoothingLength), alphaD(7.0 / (4.0 * M_PI * h * h)) {}

    double support() const { return 2.0 * h; }

    double W(double r) const
    {
        const double q = r * invH;
        const double a = std::max(1.0 - 0.5 * q, 0.0);
        const double a2 = a * a;
        return alphaD * a2 * a2 * (2.0 * q + 1.0);
    }

    double gradFactor(double r) const
    {
        const double q = r * invH;
        const double a = std::max(1.0 - 0.5 * q, 0.0);
        // dW/dq = -5 q (1 - q/2)^3 ; divided by r = q h:  -5 (1-q/2)^3 / h
        return alphaD * invH * invH * (-5.0) * a * a * a;
    }

    void evaluate(double r, double& Wr, double& F) const
    {
        const double q = r * invH;
        const double a = std::max(1.0 - 0.5 * q, 0.0);
        const double a3 = a * a * a;
        Wr = alphaD * a3 * a * (2.0 * q + 1.0);
        F = alphaD * invH * invH * (-5.0) * a3;
    }
};

} // namespace swf
