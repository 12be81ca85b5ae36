#include "sphCase.H"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>

#include "atomicFile.H"
#include "error.H"
#include "ghostOffsetField.H"
#include "migration.H"
#include "particleIO.H"
#include "stages/paddleAbsorption.H"
#include "wavemakers.H"

namespace swf {

namespace fs = std::filesystem;

namespace {

// The solver writes time folders, the .pvd and postProcessing/ into the case: say so
// before the run rather than fail at the first write.
void checkWritable(const fs::path& caseDir)
{
    for (const fs::path& p : {caseDir, caseDir / "postProcessing"})
    {
        std::error_code ec;
        if (p != caseDir && !fs::exists(p, ec)) continue;
        if (::access(p.c_str(), W_OK) != 0)
            fatal("cannot write in '" + p.string() + "' (" + std::strerror(errno) +
                  "): the solver writes its time folders, the .pvd and postProcessing/ in the case; "
                  "run it as a user who may write there, or on a copy of the case");
    }
}

// constant/g: dimensions [0 1 -2 0 0 0 0] (optional) and value (gx 0 gz), gz < 0.
void readGravity(const Dictionary& g, PhysicalProperties& properties)
{
    g.checkKeys({"dimensions", "value"});
    if (const Entry* e = g.findEntry("dimensions"))
    {
        const std::vector<double> expected{0, 1, -2, 0, 0, 0, 0};
        bool ok = e->tokens.size() == expected.size() + 2 && e->tokens.front().text == "[" &&
                  e->tokens.back().text == "]";
        for (std::size_t k = 0; ok && k < expected.size(); ++k)
            ok = e->tokens[k + 1].kind == Token::Kind::number && e->tokens[k + 1].number == expected[k];
        if (!ok) g.error("dimensions", "must be [0 1 -2 0 0 0 0] (an acceleration, m/s^2)");
    }
    const auto gv = g.get<std::array<double, 3>>("value");
    const std::string found = " found (" + shortNumber(gv[0]) + " " + shortNumber(gv[1]) + " " + shortNumber(gv[2]) + ")";
    if (gv[1] != 0) g.error("value", "the tank is 2-D in the x-z plane: gravity's y component must be 0;" + found);
    if (!(gv[2] < 0) || !std::isfinite(gv[0]) || !std::isfinite(gv[2]))
        g.error("value", "gravity must point down the z axis (z component < 0, e.g. value (0 0 -9.81);): "
                         "the still-water level and the hydrostatic start are heights in z;" + found);
    properties.gx = gv[0];
    properties.gz = gv[2];
}

// The still-water level the fluid particles fill: the top of the highest lattice row
// (z0, the position blockParticles gave it, + dx/2); NaN without fluid.
double filledLevel(const ParticleSet& P, const DomainDecomposition* domain)
{
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.isFluid(i)) top = std::max(top, P.z0[i]);
    if (domain) top = domain->comm().max(top);
    return std::isfinite(top) ? top + 0.5 * P.dx : std::numeric_limits<double>::quiet_NaN();
}

// What went wrong on some rank, thrown on every rank (a file only one rank reads):
// the message of the lowest rank that has one.
void agreeOnError(const Communicator& comm, const std::string& mine)
{
    std::vector<std::size_t> offsets;
    const auto all = comm.allGatherBytes({reinterpret_cast<const unsigned char*>(mine.data()), mine.size()}, &offsets);
    for (int r = 0; r < comm.size(); ++r)
        if (offsets[std::size_t(r) + 1] > offsets[std::size_t(r)])
            throw FatalError(std::string(reinterpret_cast<const char*>(all.data()) + offsets[std::size_t(r)],
                                         offsets[std::size_t(r) + 1] - offsets[std::size_t(r)]));
}

} // namespace

SphCase::SphCase(const std::filesystem::path& dir, const Communicator* comm) : caseDir(dir)
{
    controlDict = Dictionary::readRequired(caseDir / "system" / "controlDict", "the run control");
    runTime = std::make_unique<RunTime>(caseDir, controlDict);    // throws NothingToDo at endTime
    checkWritable(caseDir);

    const Dictionary transport = Dictionary::readRequired(caseDir / "constant" / "transportProperties", "rho0 and nu");
    transport.checkKeys({"rho0", "nu"});     // before reading: a typo is not a missing keyword
    properties.rho0 = transport.get<double>("rho0");
    properties.nu = transport.get<double>("nu");
    if (!(properties.rho0 > 0) || !std::isfinite(properties.rho0))
        transport.error("rho0", "must be positive [kg/m^3] (water: 1000), found " + shortNumber(properties.rho0));
    if (!(properties.nu >= 0) || !std::isfinite(properties.nu))
        transport.error("nu", "must not be negative [m^2/s] (water: 1e-06), found " + shortNumber(properties.nu));

    readGravity(Dictionary::readRequired(caseDir / "constant" / "g", "gravity"), properties);

    schemes = SphSchemes::read(Dictionary::readRequired(caseDir / "system" / "sphSchemes", "the method's choices"));

    const auto wavePath = caseDir / "constant" / "waveProperties";
    std::error_code ec;
    if (fs::exists(wavePath, ec)) waveProperties_ = std::make_unique<Dictionary>(Dictionary::read(wavePath));

    double t = 0;
    if (comm) readParallel(*comm, t);
    else
    {
        particles = readParticleTime(caseDir, runTime->startTimeName(), &t);
        if (schemes.wallTreatment->needsGhostOffsetsFor(particles)) readGhostOffsets(ghostOffsetFile(), particles);
    }
    schemes.chooseFor(domain ? std::size_t(domain->comm().sum(std::int64_t(particles.size()))) : particles.size());
    const auto timeFile = caseDir / runTime->startTimeName() / "uniform" / "time";
    if (fs::exists(timeFile, ec))
    {
        const Dictionary td = Dictionary::read(timeFile);
        restart = true;
        startIndex = td.get<long>("index");
        const double value = td.get<double>("value");
        if (startIndex < 0) td.error("index", "must not be negative, found " + std::to_string(startIndex));
        if (!std::isfinite(value)) td.error("value", "must be a finite time");
        td.checkKeys({"name"});
        runTime->setTime(value, startIndex);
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
        if (auto* paddle = dynamic_cast<Wavemaker*>(bodies.back().get()); paddle && paddle->absorber())
            absorbingPaddle_ = paddle;
        properties.waveCelerity = bodies.back()->waveCelerity();
        properties.wavePeriod = bodies.back()->wavePeriod();
        properties.stillWaterLevel = wm.get<double>("waterDepth");
        waveProperties_->checkNoUnknownKeys();

        // The wave theory, the hydrostatic start and the gauges all take waterDepth as the
        // still-water level: it must be the level the particles fill.
        const double level = filledLevel(particles, domain.get()), dx = particles.dx;
        if (std::isfinite(level) && !(std::abs(properties.stillWaterLevel - level) <= 0.1 * dx))
            wm.error("waterDepth", shortNumber(properties.stillWaterLevel) + " m, but the fluid particles of " +
                                       (caseDir / runTime->startTimeName() / "particles.vtp").string() +
                                       " fill the tank to z = " + shortNumber(level) + " m (dx = " + shortNumber(dx) +
                                       " m; they must agree to dx/10): set waterDepth " + shortNumber(level) +
                                       ", or change the fluid in system/blockParticlesDict and rerun blockParticles");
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
    auto solver = std::make_unique<SphSolver>(particles, schemes, properties, std::move(bodies), domain.get());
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
    if (absorbingPaddle_ && domain)
        fatal("constant/waveProperties: active absorption at the paddle is not available with -parallel (the "
              "paddle's elevation is measured on one rank); run it serially or set its type to none");
    if (absorbingPaddle_)
    {
        // The paddle's correction goes on from where the written time left it.
        const auto stateFile = caseDir / runTime->startTimeName() / "uniform" / "paddleAbsorption";
        if (restart && fs::exists(stateFile))
        {
            const Dictionary s = Dictionary::read(stateFile);
            s.checkNoUnknownKeys();
            absorbingPaddle_->absorber()->setState(s.get<double>("time"), s.get<double>("displacement"),
                                                   s.get<double>("velocity"), s.get<double>("meanError"));
            if (s.found("fieldRatioRe"))
                absorbingPaddle_->absorber()->setFieldRatio({s.get<double>("fieldRatioRe"), s.get<double>("fieldRatioIm")});
        }
        solver->addStage(std::make_unique<PaddleAbsorption>(
            *absorbingPaddle_, *solver, caseDir / "postProcessing" / "paddleAbsorption" / runTime->startTimeName()));
    }
    if (!restart) solver->setHydrostaticState();
    solver->initialiseBodies(runTime->value());
    return solver;
}

fs::path SphCase::ghostOffsetFile() const
{
    // Beside the particles of the start time; a time written by a run without them
    // (another wall treatment) takes blockParticles' (they belong to the reference pose).
    std::error_code ec;
    const fs::path atStart = caseDir / runTime->startTimeName() / "ghostOffset";
    return fs::exists(atStart, ec) ? atStart : caseDir / "0" / "ghostOffset";
}

void SphCase::readParallel(const Communicator& comm, double& t)
{
    const std::string name = runTime->startTimeName();
    std::string error;
    try
    {
        if (const fs::path pvtp = parallelParticleFile(caseDir, name); !pvtp.empty())
            particles = readParticlePieces(pvtp, comm.rank(), comm.size(), &t);
        else if (comm.master())
            particles = readParticleTime(caseDir, name, &t);
    }
    catch (const FatalError& e)
    {
        error = e.what();
    }
    agreeOnError(comm, error);
    broadcastSetData(comm, particles);
    // Every rank reads them if any rank's particles need them: particles change ranks.
    if (comm.sum(std::int64_t(schemes.wallTreatment->needsGhostOffsetsFor(particles))) > 0)
    {
        // Each rank takes its own particles' offsets from the file of the whole case.
        const auto total = std::size_t(comm.sum(std::int64_t(particles.size())));
        try
        {
            readGhostOffsets(ghostOffsetFile(), particles, total);
        }
        catch (const FatalError& e)
        {
            error = e.what();
        }
        agreeOnError(comm, error);
    }
    domain = std::make_unique<DomainDecomposition>(comm);
    domain->distribute(particles);
}

void SphCase::writeTimeParallel() const
{
    // One temporary folder for all ranks (rank 0's name), renamed into place by rank 0
    // once every piece is in it: the time appears whole or not at all.
    const Communicator& comm = domain->comm();
    const double t = runTime->value();
    const std::string suffix = [&] {
        const std::string mine = comm.master() ? temporarySuffix() : std::string();
        const auto all = comm.allGatherBytes({reinterpret_cast<const unsigned char*>(mine.data()), mine.size()});
        return std::string(all.begin(), all.end());
    }();
    const fs::path target = caseDir / runTime->timeName(), tmp = caseDir / (runTime->timeName() + suffix);
    std::string error;
    if (comm.master())
    {
        std::error_code ec;
        fs::remove_all(tmp, ec);
        fs::create_directories(tmp / "uniform", ec);
        if (ec) error = "cannot create '" + tmp.string() + "': " + ec.message();
    }
    agreeOnError(comm, error);
    try
    {
        writeParticlesVtp(tmp / pieceName(comm.rank()), domain->ownedParticles(particles), t);
    }
    catch (const FatalError& e)
    {
        error = e.what();
    }
    agreeOnError(comm, error);
    // The ghost offsets in id order on rank 0: only boundary particles have any.
    ParticleSet boundary;
    std::size_t total = 0;
    if (particles.hasGhostOffsets())
    {
        boundary = domain->gatherOwned(particles, [](const ParticleSet& P, std::size_t i) { return !P.isFluid(i); });
        total = std::size_t(comm.sum(std::int64_t(domain->nOwned())));
    }
    if (comm.master())
    {
        try
        {
            Dictionary td;
            td.set("value", t);
            td.set("name", runTime->timeName());
            td.set("index", double(runTime->timeIndex()));
            td.writeFile(tmp / "uniform" / "time", runTime->timeName() + "/uniform");
            if (particles.hasGhostOffsets())
            {
                std::vector<double> gx(total, 0.0), gz(total, 0.0);
                for (std::size_t k = 0; k < boundary.size(); ++k)
                {
                    const auto id = std::size_t(boundary.id[k]);
                    if (id >= total) fatal("particle id " + std::to_string(id) + " beyond the " + std::to_string(total) +
                                           " particles: the ghost offsets are stored by id");
                    gx[id] = boundary.ghostOffsetX[k];
                    gz[id] = boundary.ghostOffsetZ[k];
                }
                writeGhostOffsets(tmp / "ghostOffset", gx, gz, runTime->timeName());
            }
            writeParticlesPvtp(tmp / "particles.pvtp", comm.size(), particles.holdsContinuityCorrectionMean);
            renameFolderAtomically(tmp, target);
            updatePvd(caseDir);
        }
        catch (const FatalError& e)
        {
            std::error_code ec;
            fs::remove_all(tmp, ec);
            error = e.what();
        }
    }
    agreeOnError(comm, error);
}

void SphCase::writeTime(SphSolver& solver) const
{
    solver.requestNeighbourRebuild();
    if (domain) return writeTimeParallel();
    const double t = runTime->value();
    writeParticleTime(caseDir, runTime->timeName(), t, particles, [&](const std::filesystem::path& tmp) {
        std::filesystem::create_directories(tmp / "uniform");
        Dictionary td;
        td.set("value", t);
        td.set("name", runTime->timeName());
        td.set("index", double(runTime->timeIndex()));
        td.writeFile(tmp / "uniform" / "time", runTime->timeName() + "/uniform");
        if (absorbingPaddle_)
        {
            const PaddleAbsorber& a = *absorbingPaddle_->absorber();
            Dictionary state;
            state.set("time", a.updateTime());
            state.set("displacement", a.displacement(a.updateTime()));
            state.set("velocity", a.velocity());
            state.set("meanError", a.meanError());
            if (a.fieldCalibrated())
            {
                state.set("fieldRatioRe", a.fieldRatio().real());
                state.set("fieldRatioIm", a.fieldRatio().imag());
            }
            state.writeFile(tmp / "uniform" / "paddleAbsorption", runTime->timeName() + "/uniform");
        }
        if (particles.hasGhostOffsets()) writeGhostOffsets(tmp / "ghostOffset", particles, runTime->timeName());
    });
}

} // namespace swf
