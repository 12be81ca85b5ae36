// libFuzzer target: readParticlesVtp on any bytes. It must return a consistent particle
// set or throw a FatalError naming the file, never crash, abort or throw anything else.
// With SWF_FUZZ_WRITE_SEEDS=DIR set, it writes seed .vtp files into DIR and exits.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <vtkObject.h>

#include "error.H"
#include "particleIO.H"

namespace fs = std::filesystem;

namespace {

swf::ParticleSet seedParticles(std::size_t n)
{
    swf::ParticleSet ps;
    ps.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        ps.x[i] = 0.01 * double(i);
        ps.z[i] = 0.02 * double(i % 3);
        ps.u[i] = 0.1;
        ps.w[i] = -0.1 * double(i);
        ps.rho[i] = 1000 + double(i);
        ps.p[i] = 9.81 * double(i);
        ps.mass[i] = 0.1;
        ps.x0[i] = ps.x[i];
        ps.z0[i] = ps.z[i];
        ps.id[i] = std::int64_t(i);
        ps.type[i] = std::uint8_t(i % 3);
        ps.bodyId[i] = i % 3 == 2 ? 0 : -1;
    }
    ps.bodyNames = {"flap"};
    ps.dx = 0.01;
    return ps;
}

[[noreturn]] void fail(const std::string& what)
{
    std::fprintf(stderr, "fuzzParticleReader: %s\n", what.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    // VTK's own messages would flood the log; the reader collects them into its errors.
    vtkObject::GlobalWarningDisplayOff();
    if (const char* dir = std::getenv("SWF_FUZZ_WRITE_SEEDS"))
    {
        swf::writeParticlesVtp(fs::path(dir) / "five.vtp", seedParticles(5), 0.25);
        swf::writeParticlesVtp(fs::path(dir) / "empty.vtp", seedParticles(0), 0);
        std::exit(0);
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const fs::path file = fs::temp_directory_path() / ("swfFuzzParticles-" + std::to_string(::getpid()) + ".vtp");
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    try
    {
        double time = 0;
        const swf::ParticleSet ps = swf::readParticlesVtp(file, &time);
        const std::size_t n = ps.size();
        if (ps.z.size() != n || ps.u.size() != n || ps.w.size() != n || ps.rho.size() != n || ps.p.size() != n
            || ps.mass.size() != n || ps.x0.size() != n || ps.z0.size() != n || ps.id.size() != n
            || ps.type.size() != n || ps.bodyId.size() != n)
            fail("arrays of different lengths were read");
    }
    catch (const swf::FatalError& e)
    {
        if (std::string(e.what()).find(file.string()) == std::string::npos)
            fail(std::string("the message does not name the file: ") + e.what());
    }
    return 0;
}
