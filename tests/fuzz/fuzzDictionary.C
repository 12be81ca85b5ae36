// libFuzzer target: Dictionary::parse on any bytes, then every look-up on what it read,
// then the writer's output read back. Bad input may only ever give a FatalError; what
// the writer writes must read back with the same keywords.

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "dictionary.H"

namespace {

template<class T> void tryGet(const swf::Dictionary& d, const std::string& k)
{
    try
    {
        (void)d.get<T>(k);
    }
    catch (const swf::FatalError&)
    {
    }
}

void readAll(const swf::Dictionary& d)
{
    for (const std::string& k : d.keys())
    {
        tryGet<double>(d, k);
        tryGet<float>(d, k);
        tryGet<int>(d, k);
        tryGet<long>(d, k);
        tryGet<std::size_t>(d, k);
        tryGet<bool>(d, k);
        tryGet<std::string>(d, k);
        tryGet<std::array<double, 2>>(d, k);
        tryGet<std::array<double, 3>>(d, k);
        tryGet<std::vector<double>>(d, k);
        tryGet<std::vector<std::string>>(d, k);
        tryGet<std::vector<std::array<double, 3>>>(d, k);
        if (d.isDict(k))
            readAll(d.subDict(k));
    }
    try
    {
        d.checkNoUnknownKeys();
    }
    catch (const swf::FatalError&)
    {
    }
}

[[noreturn]] void fail(const char* what, const std::string& written)
{
    std::fprintf(stderr, "fuzzDictionary: %s\n--- written text ---\n%s\n", what, written.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    swf::Dictionary d;
    try
    {
        // Relative #includes find nothing there.
        d = swf::Dictionary::parse(text, "fuzz", "/nonexistent-swfFuzz");
    }
    catch (const swf::FatalError&)
    {
        return 0;
    }
    readAll(d);

    std::ostringstream os;
    d.write(os);
    swf::Dictionary back;
    try
    {
        back = swf::Dictionary::parse(os.str(), "written");
    }
    catch (const swf::FatalError& e)
    {
        fail(e.what(), os.str());
    }
    if (back.keys() != d.keys())
        fail("the written dictionary reads back with other keywords", os.str());
    return 0;
}
