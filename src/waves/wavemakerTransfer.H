#pragma once
// Linear wavemaker theory: wave height H per stroke S (full, peak-to-peak,
// at the still-water level) of flap and piston paddles in constant depth d,
// and the flap angle that a target wave height needs (physics.md eq. 20).

namespace swf {

// Flap hinged at height l = hingeFraction * d above the bottom
// (Hyun 1976, cited as 1975 in physics.md; finite-draft form, as in physics.md eq. 20 and HOS-NWT):
//   H/S = 4 sinh(kd) [k(d-l) sinh(kd) - cosh(kd) + cosh(kl)]
//         / ( k(d-l) [sinh 2kd + 2kd] )
// Evaluated after dividing through by cosh^2(kd) (see the .C), so it is exact
// to round-off from kd = 1e-6 to kd = 1e6. l = 0 is the bottom hinge
// (1.68272 at kd = 2 pi; deep-water limit 2 (1 - 1/kd); shallow limit kd/2).
// Requires kd > 0 and 0 <= hingeFraction < 1.
double flapTransferFunction(double kd, double hingeFraction = 0.0);

// Deep-water limit of the flap: H/S -> 2 (1 - 1/(k(d-l)))   (kd -> infinity).
double flapTransferDeepWater(double kd, double hingeFraction = 0.0);

// Piston (Biesel & Suquet 1951; Dean & Dalrymple 1991, ch. 6):
//   H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd) = 2 tanh^2 kd / (tanh kd + kd sech^2 kd)
// Limits: 2 in deep water, kd in shallow water.
double pistonTransferFunction(double kd);

// Which flap excursion at the still-water level drives the paddle
// (physics.md §0 point 4):
//   linearTheory: s = S/2, the stroke amplitude linear theory asks for;
//   paper:        s = S, the full stroke, which reproduces the paper's
//                 "theta0 <= 3.5 deg" (twice the linear-theory amplitude).
enum class StrokeConvention { linearTheory, paper };

struct FlapAmplitude
{
    double transfer;          // H/S from flapTransferFunction
    double stroke;            // S = H / (H/S)  [m], full linear-theory stroke
    double surfaceExcursion;  // s [m], amplitude of the flap at the still-water level
    double theta0;            // atan(s / (d - l)) [rad], flap angle amplitude
};

// Flap motion that makes a wave of height H (linear theory) in depth d with
// wave number k and hinge height l [m] above the bottom (physics.md eq. 20):
//   S = H / (H/S),  s = S/2 or S (convention),  theta0 = atan(s / (d - l)).
FlapAmplitude flapAmplitude(double waveHeight, double k, double depth, double hingeHeight,
                            StrokeConvention convention);

} // namespace swf
