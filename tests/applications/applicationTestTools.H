#pragma once
// Helpers of the post-processing application tests: synthetic cases (constant/, system/,
// particles of a known wave), running a built application, reading its CSV output.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "particleIO.H"
#include "particleSet.H"
#include "timeFolders.H"

namespace swf::test {

namespace fs = std::filesystem;

inline fs::path binDir() { return fs::path(SWF_BINARY_DIR) / "bin"; }

// A fresh, empty folder under the build tree's tests/applications/.
inline fs::path freshCase(const std::string& name)
{
    const fs::path dir = fs::path(SWF_BINARY_DIR) / "tests" / "applications" / name;
    fs::remove_all(dir);
    fs::create_directories(dir / "constant");
    fs::create_directories(dir / "system");
    return dir;
}

inline void writeText(const fs::path& file, const std::string& text)
{
    fs::create_directories(file.parent_path());
    std::ofstream os(file);
    os << text;
}

inline std::string readText(const fs::path& file)
{
    std::ifstream is(file);
    std::stringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

// constant/{waveProperties,transportProperties,g} and system/sphSchemes (the tutorial's).
inline void writeTankFiles(const fs::path& dir, double depth, double height, double wavelength,
                           const std::string& ramp = "{ type tanh; duration 2; }")
{
    std::ostringstream wp;
    wp.precision(12);
    wp << "FoamFile { version 2.0; format ascii; class dictionary; object waveProperties; }\n"
       << "wavemaker\n{\n    type flap;\n    body flap;\n    hinge (0 0 0);\n    waterDepth " << depth
       << ";\n    waveHeight " << height << ";\n    waveLength " << wavelength
       << ";\n    strokeConvention linearTheory;\n    ramp " << ramp << "\n}\n";
    writeText(dir / "constant" / "waveProperties", wp.str());
    writeText(dir / "constant" / "transportProperties",
              "FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }\nrho0 1000;\nnu 1e-06;\n");
    writeText(dir / "constant" / "g",
              "FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; object g; }\n"
              "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 -9.81);\n");
    // The tutorial's template, with its preset placeholder filled as makeCase does.
    std::ifstream in(fs::path(SWF_SOURCE_DIR) / "tutorials" / "flapWaveTank" / "template" / "system" / "sphSchemes");
    std::string schemes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t at; (at = schemes.find("@PRESET@")) != std::string::npos;) schemes.replace(at, 8, "default");
    writeText(dir / "system" / "sphSchemes", schemes);
}

// A waveGauges-format table: header, then rows of eta(g, t).
template<class F>
void writeElevationTable(const fs::path& file, const std::vector<double>& x, double swl, const std::vector<double>& t, F eta)
{
    std::ostringstream os;
    os.precision(12);
    os << "# Surface elevation eta = z* - " << swl << " [m], synthetic\n";
    for (std::size_t g = 0; g < x.size(); ++g) os << "# Gauge " << g << " (" << x[g] << " 0 0)\n";
    os << "# Time";
    for (std::size_t g = 0; g < x.size(); ++g) os << "  eta" << g;
    os << "\n";
    for (double ti : t)
    {
        os << ti;
        for (std::size_t g = 0; g < x.size(); ++g) os << ' ' << eta(g, ti);
        os << '\n';
    }
    writeText(file, os.str());
}

struct RunResult
{
    int status = -1;
    std::string out, err;
};

// Runs "bin/<app> <args>" (a shell command line), capturing stdout and stderr.
inline RunResult runApp(const std::string& app, const std::string& arguments, const fs::path& scratch)
{
    const fs::path out = scratch / ("." + app + ".out"), err = scratch / ("." + app + ".err");
    const std::string cmd = (binDir() / app).string() + " " + arguments + " > '" + out.string() + "' 2> '" + err.string() + "'";
    const int rc = std::system(cmd.c_str());
    RunResult r;
    r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    r.out = readText(out);
    r.err = readText(err);
    return r;
}

// table1.csv: quantity -> (theory, sph, errorPercent) as strings (empty when missing).
inline std::map<std::string, std::vector<std::string>> readTable1(const fs::path& file)
{
    std::map<std::string, std::vector<std::string>> rows;
    std::ifstream is(file);
    std::string line;
    std::getline(is, line);
    while (std::getline(is, line))
    {
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
        while (f.size() < 4) f.push_back("");
        rows[f[0]] = {f[1], f[2], f[3]};
    }
    return rows;
}

inline double number(const std::string& s) { return s.empty() ? NAN : std::stod(s); }

// Linear (Airy) wave of amplitude a, wave number k, in depth d, as particles: a lattice of
// spacing dx (rest positions x0, z0, cell centres from dx/2) over 0 <= x0 < length (d/dx rows), each
// particle displaced by the linear orbital motion at phase theta = k x0 - omega t,
//   x = x0 - a cosh(k z0)/sinh(kd) sin(theta),  z = z0 + a sinh(k z0)/sinh(kd) cos(theta) + zbar(z0),
//   u = a omega cosh(k z0)/sinh(kd) cos(theta), w = a omega sinh(k z0)/sinh(kd) sin(theta),
// plus the second-order mean rise zbar = k a^2 sinh(2 k z0)/(4 sinh^2 kd) that keeps the
// particles' volume (the linear map alone compresses the fluid by (ka)^2 and then carries no
// potential energy at all). Masses rho dx^2, density rho.
inline ParticleSet airyParticles(double a, double k, double d, double t, double dx, double length,
                                 bool meanRise = true, double rho = 1000, double g = 9.81)
{
    const double omega = std::sqrt(g * k * std::tanh(k * d)), s = std::sinh(k * d);
    ParticleSet P;
    P.dx = dx;
    const long nx = std::lround(length / dx), nz = std::lround(d / dx);
    for (long ix = 0; ix < nx; ++ix)
        for (long iz = 0; iz < nz; ++iz)
        {
            const double x0 = (double(ix) + 0.5) * dx, z0 = (double(iz) + 0.5) * dx;
            const double th = k * x0 - omega * t;
            const double A = a * std::cosh(k * z0) / s, B = a * std::sinh(k * z0) / s;
            const double rise = meanRise ? k * a * a * std::sinh(2 * k * z0) / (4 * s * s) : 0.0;
            const std::size_t i = P.add(x0 - A * std::sin(th), z0 + B * std::cos(th) + rise, ParticleType::fluid);
            P.u[i] = A * omega * std::cos(th);
            P.w[i] = B * omega * std::sin(th);
            P.rho[i] = rho;
            P.mass[i] = rho * dx * dx;
            P.x0[i] = x0;
            P.z0[i] = z0;
        }
    return P;
}

} // namespace swf::test
