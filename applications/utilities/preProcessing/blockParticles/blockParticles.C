// blockParticles: the particle geometry of a case, from system/blockParticlesDict.
//
//   dx      0.01;          // particle spacing, in the units of the dictionary
//   scale   0.25;          // multiplies every length, dx included (as blockMesh's scale)
//   regions { <name> { type fluidBox | fluidPolygon | wall | slope | body; ... } }
//
// See regions.H for each type. Writes <case>/0/particles.vtp and <case>/<case>.pvd,
// then prints a summary. Nothing is written unless the whole dictionary is valid.

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>

#include "argList.H"
#include "dictionary.H"
#include "particleIO.H"
#include "particleSet.H"
#include "regions.H"
#include "spatialHash.H"

using namespace swf;
using namespace swf::blockParticles;

namespace {

struct Box { double xmin = 1e300, xmax = -1e300, zmin = 1e300, zmax = -1e300; };

Box boundsOf(const std::vector<Point>& pts)
{
    Box b;
    for (const auto& p : pts)
    {
        b.xmin = std::min(b.xmin, p[0]); b.xmax = std::max(b.xmax, p[0]);
        b.zmin = std::min(b.zmin, p[1]); b.zmax = std::max(b.zmax, p[1]);
    }
    return b;
}

} // namespace

int main(int argc, char** argv)
{
    ArgList args("blockParticles", "Generate the initial particles of a case from system/blockParticlesDict");
    args.parse(argc, argv);
    applyThreadDefaults(argv);   // may restart once with OMP_WAIT_POLICY set (threading.H)
    try
    {
        args.printBanner(std::cout);
        const auto dictFile = args.caseDir() / "system" / "blockParticlesDict";
        const Dictionary dict = Dictionary::read(dictFile);

        const double scale = dict.getOrDefault<double>("scale", 1.0);
        if (!(scale > 0)) dict.error("scale", "must be positive, found " + std::to_string(scale));
        const double dxUnscaled = dict.get<double>("dx");
        if (!(dxUnscaled > 0)) dict.error("dx", "must be positive, found " + std::to_string(dxUnscaled));
        const double dx = scale * dxUnscaled;
        const Dictionary& regionsDict = dict.subDict("regions");
        dict.checkNoUnknownKeys();

        std::vector<GeneratedRegion> regions;
        for (const auto& name : regionsDict.keys())
        {
            if (!regionsDict.isDict(name))
                regionsDict.error(name, "a region is a sub-dictionary: " + name + " { type ...; }");
            regions.push_back(generateRegion(regionsDict.subDict(name), name, scale, dx));
        }
        if (regions.empty()) dict.error("regions", "holds no region");

        // Boundary particles first: later boundary regions yield to earlier ones where
        // they overlap (closer than 0.6 dx), so two walls meeting at a joint do not clump.
        ParticleSet particles;
        particles.dx = dx;
        SpatialHash boundaryHash(dx);
        std::map<std::string, std::size_t> kept;
        Box boundaryBox;
        for (const auto& r : regions)
        {
            if (r.particleType == ParticleType::fluid) continue;
            std::int32_t body = -1;
            if (r.particleType == ParticleType::body)
            {
                body = std::int32_t(particles.bodyNames.size());
                particles.bodyNames.push_back(r.name);
            }
            std::size_t n = 0;
            for (const auto& p : r.points)
            {
                if (boundaryHash.anyWithin(p[0], p[1], 0.6 * dx)) continue;
                boundaryHash.insert(p[0], p[1]);
                particles.add(p[0], p[1], r.particleType, body);
                ++n;
            }
            kept[r.name] = n;
            const Box b = boundsOf(r.points);
            boundaryBox.xmin = std::min(boundaryBox.xmin, b.xmin); boundaryBox.xmax = std::max(boundaryBox.xmax, b.xmax);
            boundaryBox.zmin = std::min(boundaryBox.zmin, b.zmin); boundaryBox.zmax = std::max(boundaryBox.zmax, b.zmax);
        }

        // Fluid: the lattice points of each fluid region, minus those near a boundary
        // particle (0.75 dx, see regions.H) and those already taken by an earlier region.
        SpatialHash fluidHash(dx);
        for (const auto& r : regions)
        {
            if (r.particleType != ParticleType::fluid) continue;
            const Box b = boundsOf(r.points);
            if (!r.points.empty() &&
                (b.xmax < boundaryBox.xmin || b.xmin > boundaryBox.xmax || b.zmax < boundaryBox.zmin ||
                 b.zmin > boundaryBox.zmax))
                regionsDict.error(r.name, "region '" + r.name + "' lies outside every wall and body");
            std::size_t n = 0;
            for (const auto& p : r.points)
            {
                if (boundaryHash.anyWithin(p[0], p[1], 0.75 * dx)) continue;
                if (fluidHash.anyWithin(p[0], p[1], 0.5 * dx)) continue;
                fluidHash.insert(p[0], p[1]);
                particles.add(p[0], p[1], ParticleType::fluid);
                ++n;
            }
            if (n == 0)
                regionsDict.error(r.name, "region '" + r.name + "' holds no particle at dx = " + std::to_string(dx) +
                                              " (smaller than the spacing, or entirely inside a wall)");
            kept[r.name] = n;
        }

        // Stable ids in generation order.
        for (std::size_t i = 0; i < particles.size(); ++i) particles.id[i] = std::int64_t(i);

        const double minDistance = smallestDistance(particles.x, particles.z, dx);

        if (minDistance < 0.5 * dx)
        {
            std::cerr << "blockParticles: particles closer than dx/2 (" << minDistance / dx
                      << " dx): check overlapping regions\n";
            std::cerr << "    Nothing was written.\n";
            return 1;
        }
        writeParticleTime(args.caseDir(), "0", 0.0, particles);

        // Summary.
        std::cout << "Regions\n";
        for (const auto& r : regions)
            std::cout << "    " << std::left << std::setw(16) << r.name << std::setw(14) << r.type
                      << std::right << std::setw(10) << kept[r.name] << " particles\n";
        const Box all = boundsOf([&] {
            std::vector<Point> pts(particles.size());
            for (std::size_t i = 0; i < particles.size(); ++i) pts[i] = {particles.x[i], particles.z[i]};
            return pts;
        }());
        std::cout << "Particles\n"
                  << "    fluid  " << particles.count(ParticleType::fluid) << "\n"
                  << "    wall   " << particles.count(ParticleType::wall) << "\n"
                  << "    body   " << particles.count(ParticleType::body) << "\n"
                  << "    total  " << particles.size() << "\n"
                  << "Spacing dx = " << dx << " m\n"
                  << "Extents x " << all.xmin << " .. " << all.xmax << " m, z " << all.zmin << " .. " << all.zmax << " m\n"
                  << "Smallest distance between particles " << minDistance << " m = " << minDistance / dx << " dx\n";
        std::cout << "Wrote " << (args.caseDir() / "0" / "particles.vtp").string() << "\n"
                  << "ParaView: open " << pvdFile(args.caseDir()).string() << "\n"
                  << "End\n";
        return 0;
    }
    catch (const FatalError& e)
    {
        std::cerr << "\n--> blockParticles: " << e.what() << "\n    Nothing was written.\n";
        return 1;
    }
}
