#include "sphCase.H"

#include <cmath>

#include "particleIO.H"
#include "wavemakers.H"

namespace swf {

SphCase::SphCase(const std::filesystem::path& dir) : caseDir(dir)
{
    controlDict = Dictionary::readRequired(caseDir / "system" / "controlDict", "the run control");
    runTime = std::make_unique<RunTime>(caseDir, controlDict);

    const Dictionary transport = Dictionary::readRequired(caseDir / "constant" / "transportProperties", "rho0 and nu");
    properties.rho0 = transport.get<double>("rho0");
    properties.nu = transport.get<double>("nu");
    if (!(properties.rho0 > 0)) transport.error("rho0", "must be positive");
    if (!(properties.nu >= 0)) transport.error("nu", "must not be negative");
    transport.checkNoUnknownKeys();

    const Dictionary g = Dictionary::readRequired(caseDir / "constant" / "g", "gravity");
    const auto gv = g.get<std::array<double, 3>>("value");
    properties.gx = gv[0];
    properties.gz = gv[2];
    if (gv[1] != 0) g.error("value", "the tank is 2-D in the x-z plane: gravity's y component must be 0");
    g.checkKeys({"dimensions"});

    schemes = SphSchemes::read(Dictionary::readRequired(caseDir / "system" / "sphSchemes", "the method's choices"));

    const auto wavePath = caseDir / "constant" / "waveProperties";
    if (std::filesystem::exists(wavePath)) waveProperties_ = std::make_unique<Dictionary>(Dictionary::read(wavePath));

    double t = 0;
    particles = readParticleTime(caseDir, runTime->startTimeName(), &t);
    schemes.chooseFor(particles.size());
    const auto timeFile = caseDir / runTime->startTimeName() / "uniform" / "time";
    if (std::filesystem::exists(timeFile))
    {
        const Dictionary td = Dictionary::read(timeFile);
        restart = true;
        startIndex = td.get<long>("index");
        runTime->setTime(td.get<double>("value"), startIndex);
    }
    else
        runTime->setTime(runTime->startTime(), 0);
}

std::unique_ptr<SphSolver> SphCase::makeSolver()
{
    std::vector<std::unique_ptr<BodyMotion>> bodies;
    const double g = std::hypot(properties.gx, properties.gz);
    if (waveProperties_)
    {
        const Dictionary& wm = waveProperties_->subDict("wavemaker");
        bodies.push_back(makeWavemaker(particles, wm, g));
        properties.waveCelerity = bodies.back()->waveCelerity();
        properties.stillWaterLevel = wm.get<double>("waterDepth");
        waveProperties_->checkNoUnknownKeys();
    }
    if (!particles.bodyNames.empty() && bodies.size() < particles.bodyNames.size())
        for (const auto& name : particles.bodyNames)
        {
            bool moved = false;
            for (const auto& b : bodies) moved = moved || b->bodyName() == name;
            if (!moved)
                fatal("body '" + name + "' of the particles has no motion: add a wavemaker { body " + name +
                      "; ... } to " + (caseDir / "constant" / "waveProperties").string() +
                      ", or make it a wall in system/blockParticlesDict");
        }
    auto solver = std::make_unique<SphSolver>(particles, schemes, properties, std::move(bodies));
    // The stages a case adds to the step (stage.H), one entry each.
    const auto modelsPath = caseDir / "constant" / "sphModels";
    if (std::filesystem::exists(modelsPath))
    {
        const Dictionary models = Dictionary::read(modelsPath);
        for (const auto& name : models.keys())
        {
            if (!models.isDict(name))
                models.error(name, "a stage is a dictionary: " + name + " { type ...; }; valid types: " +
                                       [] { std::string s; for (const auto& n : stageRegistry().names()) s += n + " "; return s; }());
            const Dictionary& d = models.subDict(name);
            solver->addStage(stageRegistry().select(d, "type", "", name, d, *solver));
        }
        models.checkNoUnknownKeys();
    }
    if (!restart) solver->setHydrostaticState();
    solver->initialiseBodies(runTime->value());
    return solver;
}

void SphCase::writeTime(SphSolver& solver) const
{
    solver.requestNeighbourRebuild();
    const double t = runTime->value();
    writeParticleTime(caseDir, runTime->timeName(), t, particles, [&](const std::filesystem::path& tmp) {
        std::filesystem::create_directories(tmp / "uniform");
        Dictionary td;
        td.set("value", t);
        td.set("name", runTime->timeName());
        td.set("index", double(runTime->timeIndex()));
        td.writeFile(tmp / "uniform" / "time", runTime->timeName() + "/uniform");
    });
}

} // namespace swf
