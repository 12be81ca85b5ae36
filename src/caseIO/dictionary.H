#pragma once
// An OpenFOAM-syntax dictionary: the case's configuration files.
//
// Syntax accepted (the subset of OpenFOAM's that this project writes and ships,
// every file of which foamDictionary also reads):
//   FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
//   keyword value;            value: number, word, "string", or a list
//   keyword ( 1 2 3 );        lists, nested: ( (0 0 0) (1 0 0) )
//   keyword (0 -9.81 0);      a vector is a list of 3 numbers
//   name { ... }              sub-dictionary (keys keep the order of the file)
//   // and /* */ comments
//   #include "file"           relative to the including file's folder
//   $name  $sub.name  $:top.sub.name   substitution, searched from the current
//                             scope outwards ($:... from the top); `$dict;` as an
//                             entry merges that dictionary's entries here
//                             (OpenFOAM does not search outwards for the `a` of
//                             `$a.b`: shipped files should write $..a.b or $:a.b)
//   a repeated keyword replaces the earlier value in place; dictionaries merge
//
// Reading is strict: a missing ';' or '}' is an error with the file and line.
// Look-ups record every keyword the reader asked for (found or defaulted);
// checkNoUnknownKeys() then reports any keyword the file has that no one asked
// for, with the nearest asked-for keyword as a suggestion.
//
// Hostile input gets a FatalError, never a crash: nesting deeper than 128 levels, an
// #include chain deeper than 32 files or one that includes itself, an #include of
// anything but a regular file, files over 64 MB, and substitutions that copy more
// than about two million values are refused with the file and line (dictionaryParser.H).
// Look-up is by hash, so reading and looking up n entries takes time linear in n.
//
// Sources: dictionaryToken (values), dictionaryLexer, dictionaryParser (entries,
// sub-dictionaries, lists), dictionaryExpansion (#include, $variables, merging),
// dictionaryConverter (typed look-up), dictionary.C (look-up, checks, building),
// dictionaryWriter.

#include <array>
#include <filesystem>
#include <iosfwd>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

#include "dictionaryConverter.H"
#include "dictionaryToken.H"
#include "error.H"

namespace swf {

class Dictionary;

// One entry of a dictionary: a value (one or more tokens before ';') or a sub-dictionary.
struct Entry
{
    std::string keyword;
    int line = 0;
    std::string file;                       // where it was read (an #include'd file may differ from the dictionary's)
    std::vector<Token> tokens;              // for a value entry
    std::shared_ptr<Dictionary> dict;       // for a sub-dictionary entry
    bool isDict() const { return static_cast<bool>(dict); }
};

class Dictionary
{
public:
    Dictionary() = default;
    // Copies are deep (sub-dictionaries are copied, not shared) and every parent()
    // points into the copy. A copy or move constructed stands alone (parent() ==
    // nullptr); assigning into a sub-dictionary keeps its place in its tree.
    Dictionary(const Dictionary& other);
    Dictionary(Dictionary&& other) noexcept;
    Dictionary& operator=(const Dictionary& other);
    Dictionary& operator=(Dictionary&& other) noexcept;

    // Parse a file (the FoamFile header is read and kept apart from the entries).
    // Throws FatalError naming the file if it is missing or malformed.
    static Dictionary read(const std::filesystem::path& file);
    // As read, but a missing file is "cannot find FILE (what it holds)".
    static Dictionary readRequired(const std::filesystem::path& file, const std::string& what);
    // Parse text; `sourceName` is used in messages and `includeDir` resolves #include.
    static Dictionary parse(const std::string& text, const std::string& sourceName,
                            const std::filesystem::path& includeDir = ".");

    // -- Look-up ------------------------------------------------------------------
    bool found(const std::string& keyword) const;       // records the keyword as known
    bool isDict(const std::string& keyword) const;
    const Dictionary& subDict(const std::string& keyword) const;        // error if missing
    // Sub-dictionary if present, otherwise an empty dictionary with this one's file name.
    const Dictionary& subDictOrEmpty(const std::string& keyword) const;

    // Typed look-up. Supported T: double, float, int, long, std::size_t, bool
    // (true/false/on/off/yes/no), std::string (a word or a string),
    // std::array<double,2>, std::array<double,3>, and std::vector of any of these
    // (one DictionaryConverter<T> each, dictionaryConverter.H).
    // A wrong type or a missing keyword is a FatalError naming file, line and keyword.
    template<class T> T get(const std::string& keyword) const;
    template<class T> T getOrDefault(const std::string& keyword, const T& deflt) const;

    // A word that must be one of `valid`; otherwise an error listing them.
    std::string getWord(const std::string& keyword, const std::vector<std::string>& valid) const;
    std::string getWordOrDefault(const std::string& keyword, const std::vector<std::string>& valid,
                                 const std::string& deflt) const;

    // Keywords in file order, and the raw entries.
    std::vector<std::string> keys() const;
    std::vector<std::string> unaskedKeys() const;   // entries no look-up has asked for yet
    const Entry* findEntry(const std::string& keyword) const;   // nullptr if absent

    // -- Checks -------------------------------------------------------------------
    // Throws if the file has a keyword that was never looked up:
    // "system/sphSchemes:12: unknown keyword 'shiftng' in shifting; did you mean 'shifting'?"
    // Applies to this dictionary only (sub-dictionaries check themselves).
    void checkNoUnknownKeys() const;
    // Same, with an explicit list of the valid keywords (recorded as known first).
    void checkKeys(const std::vector<std::string>& valid) const;

    // A FatalError at this keyword's line: "file:line: keyword 'k': message".
    [[noreturn]] void error(const std::string& keyword, const std::string& message) const;
    const std::string& fileName() const { return fileName_; }
    int lineOf(const std::string& keyword) const;       // 0 if absent
    int startLine() const { return startLine_; }        // line of the opening '{' (0 for a file)
    const std::string& name() const { return name_; }   // keyword of a sub-dictionary, "" for a file
    // The file's FoamFile header (version, format, class, object...), nullptr if it has none.
    const Dictionary* header() const { return header_.get(); }

    // -- Building and writing -----------------------------------------------------
    void set(const std::string& keyword, const Token& value);     // replaces or appends
    void set(const std::string& keyword, double value);
    void set(const std::string& keyword, const std::string& word);
    void set(const std::string& keyword, const std::array<double,3>& v);
    void set(const std::string& keyword, const std::vector<double>& v);
    Dictionary& addSubDict(const std::string& keyword);          // replaces or appends
    void remove(const std::string& keyword);

    // Write as an OpenFOAM file: banner comment, FoamFile header (class dictionary,
    // object `objectName`, location when non-empty), entries, end banner.
    void writeFile(std::ostream& os, const std::string& objectName, const std::string& location = "") const;
    // Entries only, indented by `indent` levels of 4 spaces.
    void write(std::ostream& os, int indent = 0) const;
    // Atomic write (temporary file in the same folder, then rename).
    void writeFile(const std::filesystem::path& file, const std::string& location = "") const;

    const Dictionary* parent() const { return parent_; }

private:
    friend class DictionaryParser;
    std::vector<Entry> entries_;
    std::string fileName_;
    std::string name_;
    int startLine_ = 0;
    const Dictionary* parent_ = nullptr;
    std::unordered_map<std::string, std::size_t> index_;     // keyword -> position in entries_
    mutable std::set<std::string> asked_;
    std::shared_ptr<Dictionary> header_;                 // FoamFile, kept out of entries_
    // Empty stand-ins handed out by subDictOrEmpty(), so the reference stays valid.
    mutable std::map<std::string, std::shared_ptr<Dictionary>> emptySubDicts_;
    void reparent();    // points the direct sub-dictionaries' parent() here
    void reindex();
    // The value entry for get<T>: records the keyword; missing or a sub-dictionary is an error.
    const Entry& valueEntry(const std::string& keyword, const char* what) const;
    [[noreturn]] static void conversionError(const std::string& keyword, const Entry& e, const char* what);
};

template<class T> T Dictionary::get(const std::string& keyword) const
{
    using Converter = DictionaryConverter<T>;
    const Entry& e = valueEntry(keyword, Converter::what);
    T value{};
    if (!Converter::from(e.tokens, value))
        conversionError(keyword, e, Converter::what);
    return value;
}

template<class T> T Dictionary::getOrDefault(const std::string& keyword, const T& deflt) const
{
    asked_.insert(keyword);
    return findEntry(keyword) ? get<T>(keyword) : deflt;
}

} // namespace swf
