#pragma once
// waveGauges: the free-surface elevation at a list of x positions during the run.
//
//   gauges
//   {
//       type            waveGauges;
//       x               (0.5 1.0);          // gauge positions [m]  -- and/or --
//       line            { start 0.25; end 1.25; nPoints 5; }     // nPoints 1 to 10000
//       sampleInterval  0.005;             // [s]; 0 (default) samples every time step
//       stillWaterLevel 0.25;              // [m]; default: waterDepth of constant/waveProperties
//   }
//
// Every gauge must stand over the water at rest (the fluid's x extent at the start);
// stillWaterLevel must lie within the tank; sampleInterval as functionObject.H.
//
// Writes postProcessing/<name>/<startTime>/surfaceElevation.dat: a header naming each
// gauge, then "time eta_0 eta_1 ..." (eta = z* - stillWaterLevel, see surfaceElevation.H;
// NaN where no fluid is under the gauge). Lines are flushed as they are written.

#include <fstream>

#include "functionObject.H"
#include "surfaceElevation.H"

namespace swf {

class WaveGauges : public FunctionObject
{
public:
    WaveGauges(const std::string& name, const Dictionary& dict, const RunTime& runTime, const SphSolver& solver);

    void start(const SphSolver& solver, const RunTime& runTime) override;
    void execute(const SphSolver& solver, const RunTime& runTime) override;
    const std::vector<double>& positions() const { return x_; }

    // Gauge positions from a dictionary with `x (...)` and/or `line { start; end; nPoints; }`;
    // with a tank, each must stand over its water (an error at the entry otherwise).
    static std::vector<double> readPositions(const Dictionary& dict, const TankExtent* tank = nullptr);
    // The error for a gauge outside the water ("" when x is inside), for messages.
    static std::string outsideWater(double x, std::size_t index, const TankExtent& tank);
    // The table's header, shared with probeWaves.
    static void writeHeader(std::ostream& os, const std::vector<double>& x, double stillWaterLevel);

private:
    std::vector<double> x_;
    double sampleInterval_ = 0, nextSample_ = 0;
    SurfaceElevation elevation_;
    std::ofstream out_;
};

} // namespace swf
