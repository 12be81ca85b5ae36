// Tests of the OpenFOAM-syntax dictionary: parsing, substitution, error messages
// (with their line numbers), typed look-up, keyword checks, writing.

#include "dictionary.H"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;
using swf::Dictionary;
using swf::FatalError;
using swf::Token;
using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

namespace {

// The FatalError message thrown by f, or a marker that none was thrown.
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
    return "<no FatalError thrown>";
}

#define EXPECT_CONTAINS(haystack, needle) \
    EXPECT_NE(std::string(haystack).find(needle), std::string::npos) \
        << "message: " << (haystack) << "\nexpected to contain: " << (needle)

Dictionary parse(const std::string& text, const std::string& name = "testDict")
{
    return Dictionary::parse(text, name);
}

std::string parseError(const std::string& text, const std::string& name = "testDict")
{
    return fatalMessage([&] { parse(text, name); });
}

// A fresh folder under the system temporary directory, removed afterwards.
class DictionaryFiles : public ::testing::Test
{
protected:
    fs::path dir;

    void SetUp() override
    {
        std::random_device rd;
        dir = fs::temp_directory_path() / ("swfTestDictionary-" + std::to_string(rd()) + std::to_string(rd()));
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    void writeText(const fs::path& file, const std::string& text)
    {
        fs::create_directories(file.parent_path());
        std::ofstream(file) << text;
    }
};

bool bitEqual(double a, double b)
{
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Structural equality of two token lists, doubles compared bit for bit.
::testing::AssertionResult sameTokens(const std::vector<Token>& a, const std::vector<Token>& b)
{
    if (a.size() != b.size())
        return ::testing::AssertionFailure() << "sizes differ: " << a.size() << " vs " << b.size();
    for (std::size_t k = 0; k < a.size(); ++k)
    {
        if (a[k].kind != b[k].kind)
            return ::testing::AssertionFailure() << "kinds differ at " << k << ": " << toString(a[k]) << " vs "
                                                 << toString(b[k]);
        if (a[k].kind == Token::Kind::number
            && (!bitEqual(a[k].number, b[k].number) || a[k].isInteger != b[k].isInteger))
            return ::testing::AssertionFailure() << "numbers differ: " << toString(a[k]) << " vs " << toString(b[k]);
        if ((a[k].kind == Token::Kind::word || a[k].kind == Token::Kind::string) && a[k].text != b[k].text)
            return ::testing::AssertionFailure() << "text differs: " << a[k].text << " vs " << b[k].text;
        if (a[k].kind == Token::Kind::list)
            if (auto r = sameTokens(a[k].list, b[k].list); !r)
                return r;
    }
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult sameDict(const Dictionary& a, const Dictionary& b)
{
    if (a.keys() != b.keys())
        return ::testing::AssertionFailure() << "keys differ in '" << a.name() << "'";
    for (const auto& k : a.keys())
    {
        const auto* ea = a.findEntry(k);
        const auto* eb = b.findEntry(k);
        if (ea->isDict() != eb->isDict())
            return ::testing::AssertionFailure() << "'" << k << "' is a dictionary in only one";
        auto r = ea->isDict() ? sameDict(*ea->dict, *eb->dict) : sameTokens(ea->tokens, eb->tokens);
        if (!r)
            return r << " (keyword '" << k << "')";
    }
    return ::testing::AssertionSuccess();
}

} // namespace

// ---------------------------------------------------------------------------------
// Syntax
// ---------------------------------------------------------------------------------

TEST(DictionaryParse, ValueKinds)
{
    const Dictionary d = parse(R"(
        n       42;
        x       0.05;
        small   1e-6;
        g       -9.81;
        plus    +3;
        w       linearTheory;
        odd     a.b:c<d>,e-f+g;
        s       "hello world";
        q       "say \"hi\"";
        v       (0 -9.81 0);
        nested  ((0 0 0) (1 2 3));
        mixed   uniform (1 two "three");
        empty   ();
        nan     nan;
    )");
    const auto* n = d.findEntry("n");
    ASSERT_NE(n, nullptr);
    ASSERT_EQ(n->tokens.size(), 1u);
    EXPECT_EQ(n->tokens[0].kind, Token::Kind::number);
    EXPECT_TRUE(n->tokens[0].isInteger);
    EXPECT_EQ(n->tokens[0].number, 42);

    const auto& x = d.findEntry("x")->tokens[0];
    EXPECT_EQ(x.kind, Token::Kind::number);
    EXPECT_FALSE(x.isInteger);
    EXPECT_EQ(x.number, 0.05);
    EXPECT_EQ(x.text, "0.05");
    EXPECT_FALSE(d.findEntry("small")->tokens[0].isInteger);
    EXPECT_EQ(d.findEntry("small")->tokens[0].number, 1e-6);
    EXPECT_EQ(d.findEntry("g")->tokens[0].number, -9.81);
    EXPECT_EQ(d.findEntry("plus")->tokens[0].number, 3);

    EXPECT_EQ(d.findEntry("w")->tokens[0].kind, Token::Kind::word);
    EXPECT_EQ(d.findEntry("w")->tokens[0].text, "linearTheory");
    EXPECT_EQ(d.findEntry("odd")->tokens[0].kind, Token::Kind::word);
    EXPECT_EQ(d.findEntry("odd")->tokens[0].text, "a.b:c<d>,e-f+g");
    EXPECT_EQ(d.findEntry("s")->tokens[0].kind, Token::Kind::string);
    EXPECT_EQ(d.findEntry("s")->tokens[0].text, "hello world");
    EXPECT_EQ(d.findEntry("q")->tokens[0].text, "say \"hi\"");
    EXPECT_EQ(d.findEntry("nan")->tokens[0].kind, Token::Kind::word);

    const auto& v = d.findEntry("v")->tokens[0];
    ASSERT_EQ(v.kind, Token::Kind::list);
    ASSERT_EQ(v.list.size(), 3u);
    EXPECT_EQ(v.list[1].number, -9.81);

    const auto& nested = d.findEntry("nested")->tokens[0];
    ASSERT_EQ(nested.list.size(), 2u);
    EXPECT_EQ(nested.list[1].kind, Token::Kind::list);
    EXPECT_EQ(nested.list[1].list[2].number, 3);

    const auto& mixed = d.findEntry("mixed")->tokens;
    ASSERT_EQ(mixed.size(), 2u);
    EXPECT_EQ(mixed[0].text, "uniform");
    EXPECT_EQ(mixed[1].list[1].kind, Token::Kind::word);
    EXPECT_EQ(mixed[1].list[2].kind, Token::Kind::string);
    EXPECT_TRUE(d.findEntry("empty")->tokens[0].list.empty());

    EXPECT_EQ(d.keys(), (std::vector<std::string>{"n", "x", "small", "g", "plus", "w", "odd", "s", "q", "v",
                                                  "nested", "mixed", "empty", "nan"}));
}

TEST(DictionaryParse, FoamFileHeaderIsKeptApart)
{
    const Dictionary d = parse("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
                               "    object controlDict;\n}\nendTime 10;\n");
    EXPECT_EQ(d.keys(), std::vector<std::string>{"endTime"});
    ASSERT_NE(d.header(), nullptr);
    EXPECT_EQ(d.header()->get<std::string>("object"), "controlDict");
    EXPECT_FALSE(d.found("FoamFile"));

    const Dictionary bare = parse("endTime 10;");
    EXPECT_EQ(bare.header(), nullptr);
    EXPECT_EQ(bare.get<int>("endTime"), 10);
}

TEST(DictionaryParse, NestedDictionaries)
{
    const Dictionary d = parse("a 1;\nouter\n{\n    inner\n    {\n        x 2;\n    }\n    y 3;\n}\nz 4;\n");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "outer", "z"}));
    ASSERT_TRUE(d.isDict("outer"));
    const Dictionary& outer = d.subDict("outer");
    EXPECT_EQ(outer.name(), "outer");
    EXPECT_EQ(outer.startLine(), 3);
    EXPECT_EQ(outer.parent(), &d);
    EXPECT_EQ(outer.keys(), (std::vector<std::string>{"inner", "y"}));
    const Dictionary& inner = outer.subDict("inner");
    EXPECT_EQ(inner.parent(), &outer);
    EXPECT_EQ(inner.get<int>("x"), 2);
    EXPECT_EQ(inner.lineOf("x"), 6);
    EXPECT_EQ(d.lineOf("z"), 10);
    EXPECT_EQ(d.lineOf("absent"), 0);
}

TEST(DictionaryParse, CommentsAreSkippedAndLinesCounted)
{
    const Dictionary d = parse("// line comment\n"
                               "a 1; // trailing\n"
                               "/* block\n   over lines */ b 2;\n"
                               "c (1 /* inside */ 2); d x//y\n;\n"
                               "e 5;\n");
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_EQ(d.get<int>("b"), 2);
    EXPECT_EQ(d.lineOf("b"), 4);
    EXPECT_EQ(d.get<std::vector<double>>("c"), (std::vector<double>{1, 2}));
    EXPECT_EQ(d.get<std::string>("d"), "x");
    EXPECT_EQ(d.lineOf("e"), 7);
}

TEST(DictionaryParse, DuplicateKeywordReplacesInPlaceAndDictionariesMerge)
{
    const Dictionary d = parse("a 1;\nsub { x 1; y 2; }\nb 2;\na 3;\nsub { y 5; z 6; }\n");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "sub", "b"}));
    EXPECT_EQ(d.get<int>("a"), 3);
    EXPECT_EQ(d.subDict("sub").keys(), (std::vector<std::string>{"x", "y", "z"}));
    EXPECT_EQ(d.subDict("sub").get<int>("y"), 5);
}

TEST_F(DictionaryFiles, IncludeIsRelativeToTheIncludingFile)
{
    writeText(dir / "system" / "controlDict", "FoamFile { object controlDict; }\n"
                                              "a 1;\n#include \"common/values\"\n#includeIfPresent \"absent\"\nsub\n{\n    #include \"common/values\"\n}\n");
    writeText(dir / "system" / "common" / "values",
              "FoamFile { object values; }\nb 2;\n#include \"more\"\n");
    writeText(dir / "system" / "common" / "more", "c $b;\n");
    const Dictionary d = Dictionary::read(dir / "system" / "controlDict");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "c", "sub"}));
    EXPECT_EQ(d.get<int>("c"), 2);
    EXPECT_EQ(d.header()->get<std::string>("object"), "controlDict");
    EXPECT_EQ(d.subDict("sub").keys(), (std::vector<std::string>{"b", "c"}));
    // Messages about an included entry name the file it came from.
    const std::string msg = fatalMessage([&] { d.error("c", "bad"); });
    EXPECT_CONTAINS(msg, (dir / "system" / "common" / "more").string() + ":1: keyword 'c': bad");
}

TEST_F(DictionaryFiles, MissingIncludeNamesTheIncludingFileAndLine)
{
    writeText(dir / "dict", "a 1;\n\n#include \"nothere\"\n");
    const std::string msg = fatalMessage([&] { Dictionary::read(dir / "dict"); });
    EXPECT_CONTAINS(msg, (dir / "dict").string() + ":3:");
    EXPECT_CONTAINS(msg, "nothere");
    EXPECT_CONTAINS(fatalMessage([&] { Dictionary::read(dir / "absent"); }), "absent");
}

TEST(DictionaryParse, Substitution)
{
    const Dictionary d = parse(R"(
        dx      0.01;
        g       (0 -9.81 0);
        wave    { height 0.1; period 2; shape { kind stokes; } }
        sub
        {
            dx      0.02;
            local   $dx;        // the nearest scope wins
            top     $:dx;
            gravity $g;         // a list stays a list
            h       $wave.height;
            k       $:wave.shape.kind;
            two     $dx $dx;
            inList  ($dx 1);
            up      $..dx;      // the parent scope only
        }
        copy    { $wave; period 3; }
    )");
    const Dictionary& sub = d.subDict("sub");
    EXPECT_EQ(sub.get<double>("local"), 0.02);
    EXPECT_EQ(sub.get<double>("top"), 0.01);
    EXPECT_EQ(sub.get<Vec3>("gravity"), (Vec3{0, -9.81, 0}));
    EXPECT_EQ(sub.get<double>("h"), 0.1);
    EXPECT_EQ(sub.get<std::string>("k"), "stokes");
    EXPECT_EQ(sub.findEntry("two")->tokens.size(), 2u);
    EXPECT_EQ(sub.get<std::vector<double>>("inList"), (std::vector<double>{0.02, 1}));
    EXPECT_EQ(sub.get<double>("up"), 0.01);

    const Dictionary& copy = d.subDict("copy");
    EXPECT_EQ(copy.keys(), (std::vector<std::string>{"height", "period", "shape"}));
    EXPECT_EQ(copy.get<int>("period"), 3);
    EXPECT_EQ(copy.subDict("shape").parent(), &copy);
    EXPECT_EQ(d.subDict("wave").get<int>("period"), 2);

    // OpenFOAM does not make `alias $wave;` a dictionary, so neither do we.
    EXPECT_CONTAINS(parseError("wave { h 1; }\nalias $wave;\n"), "testDict:2: '$wave' is a dictionary");
}

TEST(DictionaryParse, UndefinedVariableIsAnErrorWithItsLine)
{
    EXPECT_CONTAINS(parseError("a 1;\nb $c;\n"), "testDict:2: undefined variable '$c'");
    // Only entries defined before the reference are visible, as in OpenFOAM.
    EXPECT_CONTAINS(parseError("b $a;\na 1;\n"), "testDict:1:");
}

// ---------------------------------------------------------------------------------
// Syntax errors and their lines
// ---------------------------------------------------------------------------------

TEST(DictionaryErrors, MissingSemicolon)
{
    EXPECT_CONTAINS(parseError("a 1\nb 2;\n"), "testDict:1: missing ';' after entry 'a'");
    EXPECT_CONTAINS(parseError("x 0;\n\na 1;\nb 2\n"), "testDict:4: missing ';' after entry 'b'");
    EXPECT_CONTAINS(parseError("s\n{\n    a 1;\n    b (1 2)\n}\n"), "testDict:4: missing ';' after entry 'b'");
    EXPECT_CONTAINS(parseError("a 1\nsub { }\n"), "testDict:1: missing ';' after entry 'a'");
}

TEST(DictionaryErrors, UnbalancedBraces)
{
    EXPECT_CONTAINS(parseError("a 1;\nsub\n{\n    b 2;\n"), "testDict:3: missing '}'");
    EXPECT_CONTAINS(parseError("a 1;\nsub { b 2; }\n}\n"), "testDict:3: unbalanced '}'");
    EXPECT_CONTAINS(parseError("a 1;\nb (1\n (2 3);\n"), "testDict:2: unbalanced '('");
    EXPECT_CONTAINS(parseError("a 1;\nb 1 2);\n"), "testDict:2: unbalanced ')'");
}

TEST(DictionaryErrors, UnterminatedCommentAndString)
{
    EXPECT_CONTAINS(parseError("a 1;\n\n/* never\nclosed\n"), "testDict:3: unterminated comment");
    EXPECT_CONTAINS(parseError("a 1;\nb \"open\n;\n"), "testDict:2: unterminated string");
}

// ---------------------------------------------------------------------------------
// Typed look-up
// ---------------------------------------------------------------------------------

TEST(DictionaryLookup, MissingKeywordNamesFileAndKeyword)
{
    const Dictionary d = parse("a 1;\n\nparticles\n{\n    b 2;\n}\n", "constant/sphProperties");
    EXPECT_CONTAINS(fatalMessage([&] { d.get<double>("dx"); }),
                    "constant/sphProperties: keyword 'dx' is missing in constant/sphProperties");
    EXPECT_CONTAINS(fatalMessage([&] { d.subDict("particles").get<double>("dx"); }),
                    "constant/sphProperties:4: keyword 'dx' is missing in particles");
    EXPECT_CONTAINS(fatalMessage([&] { d.subDict("nope"); }), "nope");
}

// A required keyword misspelt: the error points at the misspelt entry and names the fix.
TEST(DictionaryLookup, MissingKeywordFindsItsTypo)
{
    const Dictionary d = parse("waveModel regular;\nperiod 0.4;\nwaveHieght 0.025;\nflap { hingeHieght 0; }\n",
                               "constant/waveProperties");
    EXPECT_CONTAINS(fatalMessage([&] { d.get<double>("waveHeight"); }),
                    "constant/waveProperties:3: keyword 'waveHeight' is missing in constant/waveProperties; "
                    "'waveHieght' here: did you mean 'waveHeight'?");
    EXPECT_CONTAINS(fatalMessage([&] { d.subDict("flap").get<double>("hingeHeight"); }),
                    "constant/waveProperties:4: keyword 'hingeHeight' is missing in flap; 'hingeHieght' here");
    // A keyword that was asked for is a keyword of its own, not a typo of the missing one.
    EXPECT_CONTAINS(fatalMessage([&] { d.subDict("flapp"); }),
                    "constant/waveProperties: sub-dictionary 'flapp' is missing in constant/waveProperties");
    const Dictionary fresh = parse("piston { a 1; }\n", "constant/waveProperties");
    EXPECT_CONTAINS(fatalMessage([&] { fresh.subDict("pistn"); }),
                    "constant/waveProperties:1: sub-dictionary 'pistn' is missing in constant/waveProperties; "
                    "'piston' here: did you mean 'pistn'?");
    // Nothing near: the dictionary's own line, no suggestion.
    const std::string far = fatalMessage([&] { d.get<double>("waterDepth"); });
    EXPECT_CONTAINS(far, "constant/waveProperties: keyword 'waterDepth' is missing in constant/waveProperties");
    EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
}

TEST(DictionaryLookup, WrongTypeNamesFileLineKeywordExpectedAndFound)
{
    const Dictionary d = parse("a 1;\nkernel quintic;\nsub { x 1; }\nv (1 2);\n", "system/sphSchemes");
    const std::string msg = fatalMessage([&] { d.get<double>("kernel"); });
    EXPECT_CONTAINS(msg, "system/sphSchemes:2:");
    EXPECT_CONTAINS(msg, "'kernel'");
    EXPECT_CONTAINS(msg, "expected a number");
    EXPECT_CONTAINS(msg, "found 'quintic'");
    EXPECT_CONTAINS(fatalMessage([&] { d.get<double>("sub"); }), "system/sphSchemes:3:");
    EXPECT_CONTAINS(fatalMessage([&] { d.get<Vec3>("v"); }), "found '(1 2)'");
    EXPECT_CONTAINS(fatalMessage([&] { d.subDict("a"); }), "system/sphSchemes:1:");
}

TEST(DictionaryLookup, Numbers)
{
    const Dictionary d = parse("i 7;\nbig 1e6;\nhalf 2.5;\nneg -3;\nf 0.1;\n");
    EXPECT_EQ(d.get<int>("i"), 7);
    EXPECT_EQ(d.get<long>("big"), 1000000);
    EXPECT_EQ(d.get<std::size_t>("i"), 7u);
    EXPECT_EQ(d.get<double>("i"), 7.0);
    EXPECT_EQ(d.get<float>("f"), 0.1f);
    EXPECT_EQ(d.get<int>("neg"), -3);
    EXPECT_CONTAINS(fatalMessage([&] { d.get<int>("half"); }), "expected an integer");
    EXPECT_CONTAINS(fatalMessage([&] { d.get<std::size_t>("neg"); }), "non-negative");
}

TEST(DictionaryLookup, BoolSpellings)
{
    const Dictionary d = parse("a true; b false; c on; d off; e yes; f no; g maybe; h 1;");
    EXPECT_TRUE(d.get<bool>("a"));
    EXPECT_FALSE(d.get<bool>("b"));
    EXPECT_TRUE(d.get<bool>("c"));
    EXPECT_FALSE(d.get<bool>("d"));
    EXPECT_TRUE(d.get<bool>("e"));
    EXPECT_FALSE(d.get<bool>("f"));
    EXPECT_CONTAINS(fatalMessage([&] { d.get<bool>("g"); }), "found 'maybe'");
    EXPECT_CONTAINS(fatalMessage([&] { d.get<bool>("h"); }), "expected a switch");
}

TEST(DictionaryLookup, StringsVectorsAndPoints)
{
    const Dictionary d = parse(R"(
        w word; s "a string"; l (1 2 3);
        names (alpha "beta gamma");
        g (0 -9.81 0);
        p2 (1 2);
        pts ((0 0 0) (1 2 3) (-1 0.5 1e-3));
        pts2 ((0 0) (1 2));
        bad ((0 0 0) (1 2));
    )");
    EXPECT_EQ(d.get<std::string>("w"), "word");
    EXPECT_EQ(d.get<std::string>("s"), "a string");
    EXPECT_EQ(d.get<std::vector<double>>("l"), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(d.get<std::vector<std::string>>("names"), (std::vector<std::string>{"alpha", "beta gamma"}));
    EXPECT_EQ(d.get<Vec3>("g"), (Vec3{0, -9.81, 0}));
    EXPECT_EQ(d.get<Vec2>("p2"), (Vec2{1, 2}));
    const auto pts = d.get<std::vector<Vec3>>("pts");
    ASSERT_EQ(pts.size(), 3u);
    EXPECT_EQ(pts[2], (Vec3{-1, 0.5, 1e-3}));
    EXPECT_EQ(d.get<std::vector<Vec2>>("pts2").size(), 2u);
    EXPECT_CONTAINS(fatalMessage([&] { d.get<std::vector<Vec3>>("bad"); }), "expected a list of points");
    EXPECT_CONTAINS(fatalMessage([&] { d.get<std::string>("l"); }), "expected a word");
    EXPECT_CONTAINS(fatalMessage([&] { d.get<Vec2>("g"); }), "expected a vector (x y)");
}

TEST(DictionaryLookup, DefaultsAndSubDictOrEmpty)
{
    const Dictionary d = parse("a 2;\nsub { x 1; }\n", "f");
    EXPECT_EQ(d.getOrDefault<int>("a", 5), 2);
    EXPECT_EQ(d.getOrDefault<int>("b", 5), 5);
    EXPECT_EQ(d.getOrDefault<std::string>("c", "none"), "none");
    EXPECT_CONTAINS(fatalMessage([&] { d.getOrDefault<bool>("a", true); }), "f:1:");

    const Dictionary& empty = d.subDictOrEmpty("functions");
    EXPECT_TRUE(empty.keys().empty());
    EXPECT_EQ(empty.fileName(), "f");
    EXPECT_EQ(&empty, &d.subDictOrEmpty("functions"));
    EXPECT_EQ(d.subDictOrEmpty("sub").get<int>("x"), 1);
    d.checkNoUnknownKeys();     // every keyword was looked up
}

TEST(DictionaryLookup, GetWordListsChoicesAndSuggests)
{
    const Dictionary d = parse("a 1;\nkernel quintik;\nother zzz;\n", "system/sphSchemes");
    const std::vector<std::string> kernels{"quintic", "wendlandC2"};
    EXPECT_EQ(fatalMessage([&] { d.getWord("kernel", kernels); }),
              "system/sphSchemes:2: unknown kernel 'quintik'; valid choices: quintic wendlandC2; "
              "did you mean 'quintic'?");
    const std::string far = fatalMessage([&] { d.getWord("other", kernels); });
    EXPECT_CONTAINS(far, "valid choices: quintic wendlandC2");
    EXPECT_EQ(far.find("did you mean"), std::string::npos);
    EXPECT_EQ(d.getWordOrDefault("missing", kernels, "quintic"), "quintic");
    EXPECT_CONTAINS(fatalMessage([&] { d.getWordOrDefault("kernel", kernels, "quintic"); }), "quintik");
}

// ---------------------------------------------------------------------------------
// Keyword checks
// ---------------------------------------------------------------------------------

TEST(DictionaryCheck, UnknownKeywordSuggestsTheNearestAskedFor)
{
    const Dictionary d = parse("a 1;\nshifting\n{\n    enabled true;\n    shiftng 0.2;\n}\n", "system/sphSchemes");
    const Dictionary& s = d.subDict("shifting");
    s.getOrDefault<bool>("enabled", false);
    s.getOrDefault<double>("shifting", 0.1);
    EXPECT_EQ(fatalMessage([&] { s.checkNoUnknownKeys(); }),
              "system/sphSchemes:5: unknown keyword 'shiftng' in shifting; did you mean 'shifting'?");
    // `a` was never asked for at the top.
    EXPECT_CONTAINS(fatalMessage([&] { d.checkNoUnknownKeys(); }), "system/sphSchemes:1: unknown keyword 'a'");
    d.found("a");
    d.checkNoUnknownKeys();
}

TEST(DictionaryCheck, WithoutANearCandidateTheValidKeywordsAreListed)
{
    const Dictionary d = parse("alpha 1;\nzebra 2;\n");
    d.get<int>("alpha");
    d.found("beta");
    const std::string msg = fatalMessage([&] { d.checkNoUnknownKeys(); });
    EXPECT_CONTAINS(msg, "testDict:2: unknown keyword 'zebra'");
    EXPECT_CONTAINS(msg, "alpha beta");
    EXPECT_NO_THROW(d.checkKeys({"zebra"}));
    EXPECT_CONTAINS(fatalMessage([&] { parse("zebra 2;").checkKeys({"zebras", "lion"}); }), "did you mean 'zebras'?");
}

TEST(NearestWord, EditDistance)
{
    EXPECT_EQ(swf::nearestWord("shiftng", {"kernel", "shifting"}), "shifting");
    EXPECT_EQ(swf::nearestWord("quintik", {"quintic", "wendlandC2"}), "quintic");
    EXPECT_EQ(swf::nearestWord("abc", {"xyz"}), "");
    EXPECT_EQ(swf::nearestWord("endTme", {"endTime", "startTime"}), "endTime");
    EXPECT_EQ(swf::nearestWord("x", {}), "");
}

// ---------------------------------------------------------------------------------
// Copying
// ---------------------------------------------------------------------------------

TEST(DictionaryCopy, DeepCopyFixesParents)
{
    const Dictionary original = parse("a 1;\nouter { inner { x 1; } }\n");
    Dictionary copy = original;
    EXPECT_EQ(copy.subDict("outer").parent(), &copy);
    EXPECT_EQ(copy.subDict("outer").subDict("inner").parent(), &copy.subDict("outer"));
    EXPECT_NE(&copy.subDict("outer"), &original.subDict("outer"));
    EXPECT_EQ(copy.parent(), nullptr);

    // Changing the copy leaves the original alone.
    const_cast<Dictionary&>(copy.subDict("outer")).set("y", 2.0);
    EXPECT_FALSE(original.subDict("outer").found("y"));

    Dictionary moved = std::move(copy);
    EXPECT_EQ(moved.subDict("outer").parent(), &moved);
    EXPECT_EQ(moved.subDict("outer").subDict("inner").parent(), &moved.subDict("outer"));

    Dictionary assigned;
    assigned = original;
    EXPECT_EQ(assigned.subDict("outer").parent(), &assigned);

    // Assigning into a sub-dictionary keeps it in its tree.
    Dictionary& outer = const_cast<Dictionary&>(assigned.subDict("outer"));
    outer = parse("z { w 1; }");
    EXPECT_EQ(outer.parent(), &assigned);
    EXPECT_EQ(outer.subDict("z").parent(), &outer);
}

TEST_F(DictionaryFiles, ReadResultOwnsItsTree)
{
    writeText(dir / "d", "a { b 1; }\n");
    Dictionary d = Dictionary::read(dir / "d");
    EXPECT_EQ(d.subDict("a").parent(), &d);
    EXPECT_EQ(d.fileName(), (dir / "d").string());
}

// ---------------------------------------------------------------------------------
// Writing
// ---------------------------------------------------------------------------------

TEST(DictionaryWrite, TokenFormatting)
{
    EXPECT_EQ(toString(Token::makeNumber(0.1)), "0.1");
    EXPECT_EQ(toString(Token::makeNumber(3)), "3");
    EXPECT_EQ(toString(Token::makeNumber(1e-6)), "1e-06");
    EXPECT_EQ(toString(Token::makeNumber(1e6)), "1000000");
    EXPECT_EQ(toString(Token::makeWord("uniform")), "uniform");
    EXPECT_EQ(toString(Token::makeString("a b")), "\"a b\"");
    EXPECT_EQ(toString(Token::makeList({Token::makeNumber(0), Token::makeNumber(-9.81), Token::makeNumber(0)})),
              "(0 -9.81 0)");
    // A parsed "2.0" stays a non-integer through a write.
    EXPECT_EQ(toString(parse("a 2.0;").findEntry("a")->tokens[0]), "2.0");
}

TEST(DictionaryWrite, RoundTripIsExact)
{
    Dictionary d;
    d.set("tenth", 0.1);
    d.set("micro", 1e-6);
    d.set("threeTenths", 3 * 0.1);
    d.set("g", -9.81);
    d.set("third", 1.0 / 3.0);
    d.set("huge", 1.7976931348623157e308);
    d.set("tiny", 5e-324);
    d.set("negZero", -0.0);
    d.set("count", 12.0);
    d.set("scheme", std::string("wendlandC2"));
    d.set("title", Token::makeString("tank \"A\" run"));
    d.set("gravity", Vec3{0, -9.81, 0});
    d.set("times", std::vector<double>{0.1, 0.2, 0.30000000000000004});
    std::vector<Token> points;
    for (int k = 0; k < 20; ++k)
        points.push_back(Token::makeList({Token::makeNumber(k * 0.1), Token::makeNumber(1.0 / (k + 1)),
                                          Token::makeNumber(-k)}));
    d.set("points", Token::makeList(points));
    Dictionary& sub = d.addSubDict("regions");
    sub.addSubDict("box").set("min", Vec3{0, 0, 0});
    sub.set("empty", Token::makeList({}));

    std::ostringstream os;
    d.writeFile(os, "testDict", "system");
    const Dictionary back = Dictionary::parse(os.str(), "written");
    EXPECT_TRUE(sameDict(d, back)) << os.str();
    EXPECT_TRUE(bitEqual(back.get<double>("threeTenths"), 3 * 0.1));
    EXPECT_TRUE(bitEqual(back.get<double>("third"), 1.0 / 3.0));
    EXPECT_TRUE(std::signbit(back.get<double>("negZero")));
    EXPECT_EQ(back.get<int>("count"), 12);
    EXPECT_EQ(back.header()->get<std::string>("object"), "testDict");
    EXPECT_EQ(back.header()->get<std::string>("location"), "system");
    EXPECT_EQ(back.header()->get<std::string>("class"), "dictionary");
    EXPECT_EQ(back.subDict("regions").subDict("box").parent(), &back.subDict("regions"));

    // Writing what was read gives the same text again.
    std::ostringstream again;
    back.writeFile(again, "testDict", "system");
    EXPECT_EQ(os.str(), again.str());
}

TEST(DictionaryWrite, ParsedFileRoundTrips)
{
    const Dictionary d = parse("a 0.1; b (1 2.0 x \"s\"); c { d 1e-6; e ((0 0) (1 1)); } dims [0 1 -1 0 0 0 0];");
    std::ostringstream os;
    d.write(os);
    EXPECT_TRUE(sameDict(d, Dictionary::parse(os.str(), "w"))) << os.str();
}

TEST(DictionaryWrite, SetAndRemove)
{
    Dictionary d = parse("a 1;\nb 2;\nc 3;\n");
    d.set("a", std::string("x"));
    d.remove("b");
    d.addSubDict("c").set("k", 1.0);
    d.set("z", 1.5);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "c", "z"}));
    EXPECT_EQ(d.get<std::string>("a"), "x");
    EXPECT_EQ(d.subDict("c").parent(), &d);
    EXPECT_EQ(d.subDict("c").get<int>("k"), 1);
}

TEST_F(DictionaryFiles, WriteFileIsAtomicAndLeavesNoTemporary)
{
    Dictionary d;
    d.set("endTime", 10.0);
    const fs::path file = dir / "controlDict";
    d.writeFile(file, "system");
    d.set("endTime", 20.0);
    d.writeFile(file, "system");    // replaces the existing file

    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
        files.push_back(e.path().filename());
    EXPECT_EQ(files, std::vector<fs::path>{"controlDict"});

    const Dictionary back = Dictionary::read(file);
    EXPECT_EQ(back.get<int>("endTime"), 20);
    EXPECT_EQ(back.header()->get<std::string>("object"), "controlDict");

    EXPECT_CONTAINS(fatalMessage([&] { d.writeFile(dir / "missing" / "x"); }), "missing");
}
