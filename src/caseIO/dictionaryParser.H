#pragma once
// The dictionary parser (internal to the dictionary library): entries, sub-dictionaries
// and lists (dictionaryParser.C), and the expansions, #include and $variables, with the
// merge rule for repeated keywords (dictionaryExpansion.C).
//
// Limits, so that a hostile or broken file gives a message instead of a crash, a hang
// or an exhausted memory:
//   maxNesting         levels of '{' and '(' together (also after substitutions)
//   maxIncludeDepth    files open in an #include chain; a file that includes itself is
//                      reported at once with the chain
//   maxFileBytes       one file (the dictionary or an included one)
//   maxTotalBytes      a dictionary and all its included files together
//   maxExpandedValues  values and entries copied by $substitutions, all together
//                      (a few lines of `b ($a $a); c ($b $b); ...` double at each line)

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dictionary.H"
#include "dictionaryLexer.H"

namespace swf {

class DictionaryParser
{
public:
    static constexpr int maxNesting = 128;
    static constexpr int maxIncludeDepth = 32;
    static constexpr std::uintmax_t maxFileBytes = std::uintmax_t(64) << 20;
    static constexpr std::uintmax_t maxTotalBytes = std::uintmax_t(256) << 20;
    static constexpr std::size_t maxExpandedValues = std::size_t(1) << 21;

    // `file`: the file `text` was read from (for the include chain), empty for a string.
    DictionaryParser(const std::string& sourceName, const std::filesystem::path& file);

    // Parses a whole file's (or string's) text into `dict`.
    void parseTop(const std::string& text, Dictionary& dict, const std::filesystem::path& includeDir);

    // The text of a dictionary file, refused with a message naming `from`:`line` when it
    // is not a regular file or is larger than `limit`. Returns false if it does not exist
    // or cannot be opened.
    static bool readText(const std::filesystem::path& file, const std::string& from, int line,
                         std::uintmax_t limit, std::string& text);

    // OpenFOAM's default merge: a repeated keyword replaces the earlier value in its
    // place; two dictionaries of the same name merge recursively.
    static void add(Dictionary& dict, Entry e);

private:
    struct Include
    {
        std::string name;               // as shown in messages
        std::filesystem::path id;       // canonical path, empty for a string
        int line = 0;                   // line of the #include that opened the next one
    };
    std::vector<Include> chain_;
    int depth_ = 0;                     // '{' and '(' open at the current token
    std::uintmax_t bytesRead_ = 0;
    std::size_t expanded_ = 0;

    void parseEntries(Lexer& lex, Dictionary& dict, bool fileTop, const std::filesystem::path& includeDir);
    void entry(Lexer& lex, Dictionary& dict, const RawToken& key, bool fileTop,
               const std::filesystem::path& includeDir);
    void value(Lexer& lex, Dictionary& dict, const RawToken& t, std::vector<Token>& out, int& lastLine);
    void open(const Lexer& lex, int line);      // one more level of nesting, checked
    void close() { --depth_; }

    void include(Lexer& lex, Dictionary& dict, const RawToken& t, const std::filesystem::path& includeDir);
    void mergeVariable(Lexer& lex, Dictionary& dict, const RawToken& t);
    void substitute(const Lexer& lex, const Dictionary& dict, const RawToken& t, std::vector<Token>& out);
    // Counts copied values against maxExpandedValues and checks the nesting they bring.
    void chargeExpansion(const Lexer& lex, int line, const std::string& variable, std::size_t values, int depth);
    std::string chainText(const std::string& last) const;

    static const Entry* lookupVariable(const Dictionary& scope, const std::string& name);
    // Levels of '{' and '(' below `dict`; `values` counts its entries and values.
    static int depthOf(const Dictionary& dict, std::size_t& values);
};

} // namespace swf
