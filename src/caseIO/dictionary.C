// Construction and copying, reading, look-up, checks and building; the parts of the
// format are in dictionaryLexer, dictionaryParser, dictionaryExpansion,
// dictionaryConverter and dictionaryWriter.

#include "dictionary.H"

#include <algorithm>
#include <new>

#include "dictionaryParser.H"

namespace swf {

// ---------------------------------------------------------------------------------
// Construction, copying
// ---------------------------------------------------------------------------------

Dictionary::Dictionary(const Dictionary& other)
    : entries_(other.entries_), fileName_(other.fileName_), name_(other.name_),
      startLine_(other.startLine_), parent_(nullptr), index_(other.index_), asked_(other.asked_),
      header_(other.header_ ? std::make_shared<Dictionary>(*other.header_) : nullptr)
{
    // Each sub-dictionary's copy points its own sub-dictionaries at itself.
    for (auto& e : entries_)
        if (e.dict)
            e.dict = std::make_shared<Dictionary>(*e.dict);
    reparent();
}

Dictionary::Dictionary(Dictionary&& other) noexcept
    : entries_(std::move(other.entries_)), fileName_(std::move(other.fileName_)),
      name_(std::move(other.name_)), startLine_(other.startLine_), parent_(nullptr),
      index_(std::move(other.index_)), asked_(std::move(other.asked_)), header_(std::move(other.header_)),
      emptySubDicts_(std::move(other.emptySubDicts_))
{
    reparent();
}

Dictionary& Dictionary::operator=(const Dictionary& other)
{
    if (this != &other)
    {
        Dictionary copy(other);
        *this = std::move(copy);
    }
    return *this;
}

Dictionary& Dictionary::operator=(Dictionary&& other) noexcept
{
    if (this != &other)
    {
        entries_ = std::move(other.entries_);
        fileName_ = std::move(other.fileName_);
        name_ = std::move(other.name_);
        startLine_ = other.startLine_;
        index_ = std::move(other.index_);
        asked_ = std::move(other.asked_);
        header_ = std::move(other.header_);
        emptySubDicts_ = std::move(other.emptySubDicts_);
        // parent_ stays: this object keeps its place in its own tree.
        reparent();
    }
    return *this;
}

// Sub-dictionaries are held by pointer, so only the direct ones change parent when
// this object is copied or moved; deeper ones still point at their own (unmoved) parents.
void Dictionary::reparent()
{
    for (auto& e : entries_)
        if (e.dict)
            e.dict->parent_ = this;
    for (auto& [k, d] : emptySubDicts_)
        d->parent_ = this;
}

void Dictionary::reindex()
{
    index_.clear();
    for (std::size_t k = 0; k < entries_.size(); ++k)
        index_.emplace(entries_[k].keyword, k);
}

// ---------------------------------------------------------------------------------
// Reading
// ---------------------------------------------------------------------------------

namespace {

// Only FatalError leaves the reader: memory exhausted by a hostile file is one too.
template<class F> Dictionary guarded(const std::string& source, F&& parse)
{
    try
    {
        return parse();
    }
    catch (const FatalError&)
    {
        throw;
    }
    catch (const std::bad_alloc&)
    {
        fatal(source + ": out of memory while reading the dictionary");
    }
    catch (const std::exception& e)
    {
        fatal(source + ": cannot read the dictionary: " + e.what());
    }
}

} // namespace

Dictionary Dictionary::parse(const std::string& text, const std::string& sourceName,
                             const std::filesystem::path& includeDir)
{
    return guarded(sourceName, [&] {
        Dictionary dict;
        dict.fileName_ = sourceName;
        DictionaryParser(sourceName, {}).parseTop(text, dict, includeDir);
        return dict;
    });
}

Dictionary Dictionary::read(const std::filesystem::path& file)
{
    return guarded(file.string(), [&] {
        std::string text;
        if (!DictionaryParser::readText(file, "", 0, DictionaryParser::maxFileBytes, text))
            fatal("cannot open dictionary file '" + file.string() + "'");
        const auto dir = file.parent_path();
        Dictionary dict;
        dict.fileName_ = file.string();
        DictionaryParser(file.string(), file).parseTop(text, dict, dir.empty() ? std::filesystem::path(".") : dir);
        return dict;
    });
}

Dictionary Dictionary::readRequired(const std::filesystem::path& file, const std::string& what)
{
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        fatal("cannot find " + file.string() + " (" + what + ")");
    return read(file);
}

// ---------------------------------------------------------------------------------
// Look-up
// ---------------------------------------------------------------------------------

const Entry* Dictionary::findEntry(const std::string& keyword) const
{
    const auto found = index_.find(keyword);
    return found == index_.end() ? nullptr : &entries_[found->second];
}

std::vector<std::string> Dictionary::unaskedKeys() const
{
    std::vector<std::string> k;
    for (const auto& e : entries_)
        if (!asked_.count(e.keyword)) k.push_back(e.keyword);
    return k;
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> k;
    k.reserve(entries_.size());
    for (const auto& e : entries_)
        k.push_back(e.keyword);
    return k;
}

int Dictionary::lineOf(const std::string& keyword) const
{
    const Entry* e = findEntry(keyword);
    return e ? e->line : 0;
}

bool Dictionary::found(const std::string& keyword) const
{
    asked_.insert(keyword);
    return findEntry(keyword) != nullptr;
}

bool Dictionary::isDict(const std::string& keyword) const
{
    asked_.insert(keyword);
    const Entry* e = findEntry(keyword);
    return e && e->isDict();
}

namespace {

// "sub-dictionary 'shifting'" or the file name for a whole file.
std::string describe(const Dictionary& d)
{
    return d.name().empty() ? d.fileName() : d.name();
}

std::string joined(const std::vector<std::string>& words)
{
    std::string s;
    for (std::size_t k = 0; k < words.size(); ++k)
    {
        if (k)
            s += ' ';
        s += words[k];
    }
    return s;
}

// A required keyword that is not there: where an entry of d that nothing has asked
// for (`unasked`) is a near miss of it (within max(1, size/4) edits: a typo, not another
// keyword), the error names that entry's file and line and suggests the fix.
[[noreturn]] void missingKeyword(const Dictionary& d, const std::vector<std::string>& unasked,
                                 const std::string& what, const std::string& keyword, int dictLine)
{
    const std::string near = nearestWord(keyword, unasked, std::max<std::size_t>(1, keyword.size() / 4));
    const Entry* e = near.empty() ? nullptr : d.findEntry(near);
    if (e)
        fatalIn(e->file, e->line, what + " '" + keyword + "' is missing in " + describe(d) + "; '" + near
                                      + "' here: did you mean '" + keyword + "'?");
    fatalIn(d.fileName(), dictLine, what + " '" + keyword + "' is missing in " + describe(d));
}

} // namespace

const Dictionary& Dictionary::subDict(const std::string& keyword) const
{
    asked_.insert(keyword);
    const Entry* e = findEntry(keyword);
    if (!e) missingKeyword(*this, unaskedKeys(), "sub-dictionary", keyword, startLine_);
    if (!e->isDict())
        fatalIn(e->file, e->line, "keyword '" + keyword + "': expected a sub-dictionary { ... }, found '"
                                      + joinTokens(e->tokens) + "'");
    return *e->dict;
}

const Dictionary& Dictionary::subDictOrEmpty(const std::string& keyword) const
{
    if (isDict(keyword))
        return subDict(keyword);
    if (const Entry* e = findEntry(keyword))
        fatalIn(e->file, e->line, "keyword '" + keyword + "': expected a sub-dictionary { ... }, found '"
                                      + joinTokens(e->tokens) + "'");
    auto& empty = emptySubDicts_[keyword];
    if (!empty)
    {
        empty = std::make_shared<Dictionary>();
        empty->fileName_ = fileName_;
        empty->name_ = keyword;
        empty->parent_ = this;
    }
    return *empty;
}

void Dictionary::error(const std::string& keyword, const std::string& message) const
{
    const Entry* e = findEntry(keyword);
    fatalIn(e ? e->file : fileName_, e ? e->line : startLine_, "keyword '" + keyword + "': " + message);
}

const Entry& Dictionary::valueEntry(const std::string& keyword, const char* what) const
{
    asked_.insert(keyword);
    const Entry* e = findEntry(keyword);
    if (!e) missingKeyword(*this, unaskedKeys(), "keyword", keyword, startLine_);
    if (e->isDict())
        fatalIn(e->file, e->line, "keyword '" + keyword + "': expected " + what + ", found a sub-dictionary { ... }");
    return *e;
}

void Dictionary::conversionError(const std::string& keyword, const Entry& e, const char* what)
{
    std::string found = joinTokens(e.tokens);
    if (found.size() > 60)
        found = found.substr(0, 57) + "...";
    fatalIn(e.file, e.line, "keyword '" + keyword + "': expected " + what + ", found '" + found + "'");
}

std::string Dictionary::getWord(const std::string& keyword, const std::vector<std::string>& valid) const
{
    const std::string w = get<std::string>(keyword);
    if (std::find(valid.begin(), valid.end(), w) != valid.end())
        return w;
    const Entry* e = findEntry(keyword);
    std::string msg = "unknown " + keyword + " '" + w + "'; valid choices: " + joined(valid);
    const std::string near = nearestWord(w, valid);
    if (!near.empty())
        msg += "; did you mean '" + near + "'?";
    fatalIn(e->file, e->line, msg);
}

std::string Dictionary::getWordOrDefault(const std::string& keyword, const std::vector<std::string>& valid,
                                         const std::string& deflt) const
{
    asked_.insert(keyword);
    return findEntry(keyword) ? getWord(keyword, valid) : deflt;
}

// ---------------------------------------------------------------------------------
// Checks
// ---------------------------------------------------------------------------------

void Dictionary::checkNoUnknownKeys() const
{
    for (const auto& e : entries_)
    {
        if (asked_.count(e.keyword))
            continue;
        const std::vector<std::string> known(asked_.begin(), asked_.end());
        std::string msg = "unknown keyword '" + e.keyword + "' in " + describe(*this);
        const std::string near = nearestWord(e.keyword, known);
        if (!near.empty())
            msg += "; did you mean '" + near + "'?";
        else if (known.empty())
            msg += "; no keywords are expected here";
        else
            msg += "; valid keywords: " + joined(known);
        fatalIn(e.file, e.line, msg);
    }
}

void Dictionary::checkKeys(const std::vector<std::string>& valid) const
{
    asked_.insert(valid.begin(), valid.end());
    checkNoUnknownKeys();
}

// ---------------------------------------------------------------------------------
// Building
// ---------------------------------------------------------------------------------

void Dictionary::set(const std::string& keyword, const Token& value)
{
    Entry e;
    e.keyword = keyword;
    e.file = fileName_;
    e.tokens = {value};
    const auto found = index_.find(keyword);
    if (found != index_.end())
    {
        Entry& old = entries_[found->second];
        e.line = old.line;
        old = std::move(e);
        return;
    }
    index_.emplace(keyword, entries_.size());
    entries_.push_back(std::move(e));
}

void Dictionary::set(const std::string& keyword, double value) { set(keyword, Token::makeNumber(value)); }

void Dictionary::set(const std::string& keyword, const std::string& word) { set(keyword, Token::makeWord(word)); }

void Dictionary::set(const std::string& keyword, const std::array<double, 3>& v)
{
    set(keyword, Token::makeList({Token::makeNumber(v[0]), Token::makeNumber(v[1]), Token::makeNumber(v[2])}));
}

void Dictionary::set(const std::string& keyword, const std::vector<double>& v)
{
    std::vector<Token> items;
    items.reserve(v.size());
    for (double x : v)
        items.push_back(Token::makeNumber(x));
    set(keyword, Token::makeList(std::move(items)));
}

Dictionary& Dictionary::addSubDict(const std::string& keyword)
{
    Entry e;
    e.keyword = keyword;
    e.file = fileName_;
    e.dict = std::make_shared<Dictionary>();
    e.dict->name_ = keyword;
    e.dict->fileName_ = fileName_;
    e.dict->parent_ = this;
    Dictionary& d = *e.dict;
    const auto found = index_.find(keyword);
    if (found != index_.end())
    {
        Entry& old = entries_[found->second];
        e.line = old.line;
        old = std::move(e);
        return d;
    }
    index_.emplace(keyword, entries_.size());
    entries_.push_back(std::move(e));
    return d;
}

void Dictionary::remove(const std::string& keyword)
{
    if (std::erase_if(entries_, [&](const Entry& e) { return e.keyword == keyword; }))
        reindex();
}

} // namespace swf
