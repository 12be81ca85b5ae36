// The dictionary against hostile or broken input: depth and size limits, non-regular
// files, recursive includes, runaway substitutions, conversion errors, and a large file
// parsed in linear time. Every failure must be a FatalError naming the file and line.

#include "dictionary.H"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <array>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "testTools.H"

namespace fs = std::filesystem;
using swf::Dictionary;
using swf::FatalError;
using Vec3 = std::array<double, 3>;

namespace {

// The FatalError message thrown by f; any other exception fails the test.
template<class F> std::string fatalMessage(F&& f)
{
    try
    {
        f();
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    catch (const std::exception& e)
    {
        ADD_FAILURE() << "a std::exception that is not a FatalError escaped: " << e.what();
        return "<other exception>";
    }
    return "<no FatalError thrown>";
}

#define EXPECT_CONTAINS(haystack, needle) \
    EXPECT_NE(std::string(haystack).find(needle), std::string::npos) \
        << "message: " << (haystack) << "\nexpected to contain: " << (needle)

std::string parseError(const std::string& text)
{
    return fatalMessage([&] { Dictionary::parse(text, "testDict"); });
}

// prefix followed by k (`"literal" + std::to_string(k)` trips GCC 12's -Wrestrict).
std::string numbered(const std::string& prefix, int k)
{
    return prefix + std::to_string(k);
}

std::string repeat(const std::string& s, std::size_t n)
{
    std::string out;
    out.reserve(s.size() * n);
    for (std::size_t k = 0; k < n; ++k)
        out += s;
    return out;
}

} // namespace

TEST(DictionaryLimits, DeeplyNestedDictionariesAreAnErrorNotACrash)
{
    // One '{' per line: the limit is hit at line 129.
    EXPECT_CONTAINS(parseError(repeat("a {\n", 10000)), "testDict:129: nesting deeper than 128");
    // At the limit itself the file is fine.
    const Dictionary d = Dictionary::parse(repeat("a {\n", 128) + "x 1;\n" + repeat("}\n", 128), "testDict");
    const Dictionary* s = &d;
    for (int k = 0; k < 128; ++k)
        s = &s->subDict("a");
    EXPECT_EQ(s->get<double>("x"), 1);
}

TEST(DictionaryLimits, DeeplyNestedListsAreAnErrorNotACrash)
{
    EXPECT_CONTAINS(parseError("a " + repeat("(", 200000) + repeat(")", 200000) + ";\n"),
                    "testDict:1: nesting deeper than 128");
    // Lists inside sub-dictionaries count together with them.
    EXPECT_CONTAINS(parseError(repeat("d {\n", 100) + "v " + repeat("(", 29) + "1" + repeat(")", 29) + ";\n"
                               + repeat("}\n", 100)),
                    "testDict:101: nesting deeper than 128");
    const Dictionary ok = Dictionary::parse("v " + repeat("(", 128) + "1" + repeat(")", 128) + ";", "testDict");
    EXPECT_EQ(ok.findEntry("v")->tokens.size(), 1u);
}

TEST(DictionaryLimits, SubstitutionCannotNestDeeperThanTheLimit)
{
    // $a inside lists, and $d inside dictionaries, each within the limit alone.
    const std::string list = "a " + repeat("(", 100) + repeat(")", 100) + ";\n";
    EXPECT_CONTAINS(parseError(list + "b " + repeat("(", 40) + "$a" + repeat(")", 40) + ";\n"),
                    "testDict:2: nesting deeper than 128 levels of '{' and '(' once '$a' is substituted");
    const std::string dict = "d { " + repeat("a { ", 99) + repeat("} ", 99) + "}\n";
    EXPECT_CONTAINS(parseError(dict + repeat("x { ", 40) + "$d; " + repeat("} ", 40) + "\n"),
                    "testDict:2: nesting deeper than 128 levels of '{' and '(' once '$d' is substituted");
    // Copies of copies: each `$x;` could otherwise add the depth of x again.
    std::string chain = "d0 { a { } }\n";
    for (int k = 1; k < 200; ++k)
        chain += numbered("d", k) + " { a { $d" + std::to_string(k - 1) + "; } }\n";
    EXPECT_CONTAINS(parseError(chain), "nesting deeper than 128");
}

TEST(DictionaryLimits, SubstitutionsThatDoubleAtEachLineAreStopped)
{
    // 2^40 values if nothing stopped it.
    std::string text = "v0 (1 2);\n";
    for (int k = 1; k <= 40; ++k)
        text += numbered("v", k) + " ($v" + std::to_string(k - 1) + " $v" + std::to_string(k - 1) + ");\n";
    const std::string msg = parseError(text);
    EXPECT_CONTAINS(msg, "substitutions expand to more than 2097152 values");
    EXPECT_CONTAINS(msg, "testDict:2");   // the line where it happened: line 20 or so, not line 1
    EXPECT_EQ(msg.find("testDict:1:"), std::string::npos) << msg;
    // Dictionaries copied into dictionaries, the same way.
    std::string dicts = "d0 { x (1 2 3 4 5 6 7 8); }\n";
    for (int k = 1; k <= 40; ++k)
        dicts += numbered("d", k) + " { a { $d" + std::to_string(k - 1) + "; } b { $d" + std::to_string(k - 1)
               + "; } }\n";
    EXPECT_CONTAINS(parseError(dicts), "substitutions expand to more than");
}

TEST(DictionaryLimits, LongVariableNamesAreRefused)
{
    EXPECT_CONTAINS(parseError("a 1;\nb $" + std::string(300, 'a') + ";\n"),
                    "testDict:2: variable name '$aaaa");
    EXPECT_CONTAINS(parseError("a 1;\nb $" + std::string(300, 'a') + ";\n"), "longer than 256 characters");
}

// A fresh folder per test, removed afterwards.
class DictionaryLimitFiles : public ::testing::Test
{
protected:
    std::unique_ptr<swf::test::TempDir> tmp;
    fs::path dir;
    void SetUp() override
    {
        tmp = std::make_unique<swf::test::TempDir>();
        dir = tmp->path();
    }
};

TEST_F(DictionaryLimitFiles, SelfIncludeNamesTheChain)
{
    swf::test::writeFile(dir / "dict", "a 1;\n#include \"dict\"\n");
    const std::string msg = fatalMessage([&] { Dictionary::read(dir / "dict"); });
    EXPECT_CONTAINS(msg, (dir / "dict").string() + ":2: recursive #include of '" + (dir / "dict").string() + "'");
    EXPECT_CONTAINS(msg, (dir / "dict").string() + ":2 -> " + (dir / "dict").string());

    // Through a second file, and through a different spelling of the same path.
    swf::test::writeFile(dir / "a", "#include \"sub/b\"\n");
    swf::test::writeFile(dir / "sub" / "b", "x 1;\n\n#include \"../a\"\n");
    const std::string loop = fatalMessage([&] { Dictionary::read(dir / "a"); });
    EXPECT_CONTAINS(loop, (dir / "sub" / "b").string() + ":3: recursive #include");
    EXPECT_CONTAINS(loop, (dir / "a").string() + ":1 -> " + (dir / "sub" / "b").string() + ":3 -> ");
}

TEST_F(DictionaryLimitFiles, IncludeChainDeeperThanTheLimitNamesTheChain)
{
    for (int k = 0; k < 40; ++k)
        swf::test::writeFile(dir / numbered("f", k), "#include \"" + numbered("f", k + 1) + "\"\n");
    swf::test::writeFile(dir / "f40", "x 1;\n");
    const std::string msg = fatalMessage([&] { Dictionary::read(dir / "f0"); });
    EXPECT_CONTAINS(msg, (dir / "f32").string() + ":1: #include nested deeper than 32 files: ");
    EXPECT_CONTAINS(msg, (dir / "f0").string() + ":1 -> " + (dir / "f1").string() + ":1 -> ");
    // 32 files deep is allowed.
    swf::test::writeFile(dir / "f31", "x 2;\n");
    EXPECT_EQ(Dictionary::read(dir / "f0").get<double>("x"), 2);
}

TEST_F(DictionaryLimitFiles, IncludeOfANonRegularFileIsAnError)
{
    const std::string zero = fatalMessage([&] { Dictionary::parse("a 1;\n#include \"/dev/zero\"\n", "testDict"); });
    EXPECT_CONTAINS(zero, "testDict:2: '/dev/zero' is a character device, not a regular file");

    fs::create_directories(dir / "folder");
    swf::test::writeFile(dir / "dict", "a 1;\n\n#include \"folder\"\n");
    EXPECT_CONTAINS(fatalMessage([&] { Dictionary::read(dir / "dict"); }),
                    (dir / "dict").string() + ":3: '" + (dir / "folder").string() + "' is a directory");
    // Even when optional: it is there, but it is not a file.
    swf::test::writeFile(dir / "opt", "#includeIfPresent \"folder\"\n");
    EXPECT_CONTAINS(fatalMessage([&] { Dictionary::read(dir / "opt"); }), "is a directory");

    // A FIFO would block the reader for ever if it were opened.
    ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
    swf::test::writeFile(dir / "withPipe", "#include \"pipe\"\n");
    EXPECT_CONTAINS(fatalMessage([&] { Dictionary::read(dir / "withPipe"); }),
                    (dir / "withPipe").string() + ":1: '" + (dir / "pipe").string() + "' is a FIFO");

    // The same for the dictionary file itself.
    EXPECT_CONTAINS(fatalMessage([&] { Dictionary::read("/dev/zero"); }), "'/dev/zero' is a character device");
    EXPECT_CONTAINS(fatalMessage([&] { Dictionary::read(dir / "folder"); }), "is a directory");
    EXPECT_CONTAINS(fatalMessage([&] { Dictionary::read(dir / "pipe"); }), "is a FIFO");
}

TEST_F(DictionaryLimitFiles, OversizedFileIsRefusedWithItsSize)
{
    // Sparse: no disk is used.
    const std::uintmax_t size = (std::uintmax_t(64) << 20) + 1;
    std::ofstream(dir / "huge").put('x');
    fs::resize_file(dir / "huge", size);
    swf::test::writeFile(dir / "dict", "a 1;\n#include \"huge\"\n");
    const std::string msg = fatalMessage([&] { Dictionary::read(dir / "dict"); });
    EXPECT_CONTAINS(msg, (dir / "dict").string() + ":2: '" + (dir / "huge").string() + "' is 67108865 bytes");
    EXPECT_CONTAINS(msg, "more than the 64 MB");
    EXPECT_CONTAINS(fatalMessage([&] { Dictionary::read(dir / "huge"); }), "is 67108865 bytes");
}

TEST_F(DictionaryLimitFiles, NoFilesystemErrorEscapes)
{
    // A name too long for the file system: std::filesystem reports ENAMETOOLONG by exception.
    const fs::path tooLong = dir / std::string(5000, 'n');
    EXPECT_CONTAINS(fatalMessage([&] { Dictionary::readRequired(tooLong, "a test"); }), "nnnn");
    EXPECT_CONTAINS(fatalMessage([&] { Dictionary::read(tooLong); }), "cannot open dictionary file");
    EXPECT_CONTAINS(parseError("#include \"" + std::string(5000, 'n') + "\"\n"), "testDict:1:");
}

TEST(DictionaryLimits, ConversionErrorsNameFileLineAndKeyword)
{
    const Dictionary d = Dictionary::parse("dimensions [0 1 -2 0 0 0 0];\n"
                                           "value (0 0 0 0);\n"
                                           "word (0 zero 0);\n"
                                           "n abc;\n"
                                           "big 1e400;\n"
                                           "huge 1e300;\n"
                                           "many 3e9;\n"
                                           "neg -1;\n"
                                           "points ((0 0 0) (1 2));\n",
                                           "constant/g");
    EXPECT_CONTAINS(fatalMessage([&] { d.get<Vec3>("value"); }),
                    "constant/g:2: keyword 'value': expected a vector (x y z), found '(0 0 0 0)'");
    EXPECT_CONTAINS(fatalMessage([&] { d.get<Vec3>("word"); }), "constant/g:3: keyword 'word': expected a vector");
    EXPECT_CONTAINS(fatalMessage([&] { d.get<double>("n"); }), "constant/g:4: keyword 'n': expected a number, found 'abc'");
    // Out of double range: kept as a word, so it is no number.
    EXPECT_CONTAINS(fatalMessage([&] { d.get<double>("big"); }), "constant/g:5: keyword 'big': expected a number");
    EXPECT_CONTAINS(fatalMessage([&] { d.get<float>("huge"); }), "constant/g:6: keyword 'huge': expected a number within float range");
    EXPECT_FLOAT_EQ(Dictionary::parse("f 1e30;", "x").get<float>("f"), 1e30f);
    EXPECT_CONTAINS(fatalMessage([&] { d.get<int>("many"); }), "constant/g:7: keyword 'many': expected an integer");
    EXPECT_EQ(d.get<long>("many"), 3000000000L);
    EXPECT_CONTAINS(fatalMessage([&] { d.get<std::size_t>("neg"); }), "constant/g:8: keyword 'neg': expected a non-negative integer");
    EXPECT_CONTAINS(fatalMessage([&] { d.get<std::vector<Vec3>>("points"); }),
                    "constant/g:9: keyword 'points': expected a list of points ((x y z) ...)");
    EXPECT_EQ(d.get<std::vector<int>>("value"), std::vector<int>(4, 0));
}

// Random damage to a real dictionary; parsing it and reading every entry as every type
// may fail, but only with a FatalError.
TEST(DictionaryLimits, DamagedInputOnlyEverGivesFatalError)
{
    const std::string base = swf::test::readFile(fs::path(SWF_SOURCE_DIR) / "tutorials/flapWaveTank/template/system/sphSchemes")
                           + "\ninner { a 1; }\nsub { v (1 2 3); w ((1 2) (3 4)); s \"str\"; n 5; $inner; }\nx $sub.v;\n";
    ASSERT_GT(base.size(), 100u);
    const std::string alphabet = "{}();$#\"/*\\.:ab01e-+ \n";
    std::mt19937 rng(12345);
    int parsed = 0;
    for (int trial = 0; trial < 3000; ++trial)
    {
        std::string text = base;
        const int edits = 1 + int(rng() % 4);
        for (int k = 0; k < edits; ++k)
        {
            const std::size_t at = rng() % text.size();
            switch (rng() % 3)
            {
            case 0: text[at] = alphabet[rng() % alphabet.size()]; break;
            case 1: text.erase(at, 1 + rng() % 8); break;
            default: text.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
            }
        }
        try
        {
            const Dictionary d = Dictionary::parse(text, "damaged");
            ++parsed;
            for (const std::string& k : d.keys())
            {
                for (const auto& get : std::vector<std::function<void()>>{
                         [&] { d.get<double>(k); }, [&] { d.get<float>(k); }, [&] { d.get<int>(k); },
                         [&] { d.get<long>(k); }, [&] { d.get<std::size_t>(k); }, [&] { d.get<bool>(k); },
                         [&] { d.get<std::string>(k); }, [&] { d.get<Vec3>(k); },
                         [&] { d.get<std::vector<double>>(k); }, [&] { d.get<std::vector<Vec3>>(k); },
                         [&] { d.subDict(k); }})
                {
                    try
                    {
                        get();
                    }
                    catch (const FatalError& e)
                    {
                        EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
                    }
                }
            }
        }
        catch (const FatalError& e)
        {
            EXPECT_EQ(std::string(e.what()).rfind("damaged", 0), 0u) << e.what();
        }
        catch (const std::exception& e)
        {
            ADD_FAILURE() << "a std::exception that is not a FatalError escaped: " << e.what() << "\n" << text;
        }
    }
    // The damage is light enough that many files still parse: both paths are exercised.
    EXPECT_GT(parsed, 100);
    EXPECT_LT(parsed, 2900);
}

// 240,000 entries, about 10 MB: quadratic bookkeeping would take minutes here.
TEST(DictionaryLimits, LargeDictionaryParsesWhole)
{
    const int n = 240000;
    std::string text;
    text.reserve(std::size_t(n) * 44);
    for (int i = 0; i < n; ++i)
        text += numbered("keyword", i) + "    (" + std::to_string(i) + " 1.5 -2.25e-3 0.125);\n";
    text += "keyword17 (-1 -2 -3);\n";   // a repeated keyword replaces in place
    EXPECT_GT(text.size(), 10000000u);
    const Dictionary d = Dictionary::parse(text, "big");
    const std::vector<std::string> keys = d.keys();
    ASSERT_EQ(keys.size(), std::size_t(n));
    EXPECT_EQ(keys[17], "keyword17");
    EXPECT_EQ(keys[n - 1], numbered("keyword", n - 1));
    EXPECT_EQ(d.get<Vec3>("keyword17"), (Vec3{-1, -2, -3}));
    EXPECT_EQ(d.get<std::vector<double>>("keyword239999"), (std::vector<double>{239999, 1.5, -2.25e-3, 0.125}));
    EXPECT_EQ(d.lineOf("keyword17"), n + 1);
    for (const std::string& k : keys)
    {
        if (k != "keyword17")
        {
            ASSERT_EQ(d.get<std::vector<double>>(k)[3], 0.125) << k;
        }
    }
    d.checkNoUnknownKeys();
    // The index follows removal and re-adding.
    Dictionary e = d;
    e.remove("keyword5");
    EXPECT_FALSE(e.found("keyword5"));
    EXPECT_EQ(e.get<std::vector<double>>("keyword6")[0], 6);
    e.set("keyword5", 5.0);
    EXPECT_EQ(e.keys().back(), "keyword5");
    EXPECT_EQ(e.get<double>("keyword5"), 5);
}
