// The expansions, #include and $variables, and the merge of repeated keywords.

#include <algorithm>
#include <fstream>
#include <utility>

#include "dictionaryParser.H"

namespace swf {

namespace fs = std::filesystem;

namespace {

std::string kindOf(const fs::file_status& st)
{
    switch (st.type())
    {
    case fs::file_type::directory: return "a directory";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::fifo: return "a FIFO (named pipe)";
    case fs::file_type::socket: return "a socket";
    default: return "not a plain file";
    }
}

std::string megabytes(std::uintmax_t bytes)
{
    return std::to_string(bytes >> 20) + " MB";
}

// Levels of '(' in `t`; `values` counts it and its items.
int tokenDepth(const Token& t, std::size_t& values)
{
    ++values;
    if (t.kind != Token::Kind::list)
        return 0;
    int depth = 0;
    for (const Token& item : t.list)
        depth = std::max(depth, tokenDepth(item, values));
    return depth + 1;
}

// The entry at a dotted path (from `offset` on) below a dictionary: an exact keyword
// (keywords may contain dots) wins over descending into a sub-dictionary. A dictionary
// is reached by one sequence of keywords only, so this visits each at most once.
const Entry* descend(const Dictionary& d, const std::string& path, std::size_t offset)
{
    if (const Entry* e = d.findEntry(path.substr(offset)))
        return e;
    for (std::size_t dot = path.find('.', offset); dot != std::string::npos; dot = path.find('.', dot + 1))
    {
        const Entry* head = d.findEntry(path.substr(offset, dot - offset));
        if (head && head->isDict())
            if (const Entry* e = descend(*head->dict, path, dot + 1))
                return e;
    }
    return nullptr;
}

} // namespace

bool DictionaryParser::readText(const fs::path& file, const std::string& from, int line, std::uintmax_t limit,
                                std::string& text)
{
    std::error_code ec;
    const fs::file_status st = fs::status(file, ec);
    if (ec || !fs::exists(st))
        return false;
    // Opening a FIFO would block and a device may never end: only plain files are read.
    if (!fs::is_regular_file(st))
        fatalIn(from, line, "'" + file.string() + "' is " + kindOf(st) + ", not a regular file");
    const std::uintmax_t size = fs::file_size(file, ec);
    const auto tooLarge = [&](std::uintmax_t bytes) {
        fatalIn(from, line, "'" + file.string() + "' is " + std::to_string(bytes) + " bytes, more than the "
                                + megabytes(limit) + " a dictionary may have");
    };
    if (!ec && size > limit)
        tooLarge(size);

    std::ifstream in(file, std::ios::binary);
    if (!in)
        return false;
    text.clear();
    if (!ec)
        text.reserve(size);
    // Read in pieces up to the limit: the size may change, and /proc files report 0.
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
    {
        text.append(buffer, std::size_t(in.gcount()));
        if (text.size() > limit)
            tooLarge(text.size());
    }
    if (in.bad())
        fatalIn(from, line, "cannot read '" + file.string() + "'");
    return true;
}

std::string DictionaryParser::chainText(const std::string& last) const
{
    std::string s;
    for (const Include& i : chain_)
        s += i.name + ":" + std::to_string(i.line) + " -> ";
    return s + last;
}

void DictionaryParser::include(Lexer& lex, Dictionary& dict, const RawToken& t, const fs::path& includeDir)
{
    const bool optional = t.text == "includeIfPresent";
    if (t.text != "include" && !optional)
        fatalIn(lex.file(), t.line, "unsupported directive '#" + t.text + "'");
    const RawToken name = lex.next();
    if (name.type != RawToken::Type::string && name.type != RawToken::Type::word)
        fatalIn(lex.file(), t.line, "#" + t.text + " must be followed by a file name in quotes");

    fs::path path = name.text;
    if (path.is_relative())
        path = includeDir / path;
    std::error_code ec;
    fs::path id = fs::weakly_canonical(path, ec);
    if (ec)
        id = path.lexically_normal();

    chain_.back().line = t.line;
    for (const Include& open : chain_)
        if (!open.id.empty() && open.id == id)
            fatalIn(lex.file(), t.line, "recursive #include of '" + path.string() + "': " + chainText(path.string()));
    if (int(chain_.size()) > maxIncludeDepth)
        fatalIn(lex.file(), t.line, "#include nested deeper than " + std::to_string(maxIncludeDepth)
                                        + " files: " + chainText(path.string()));

    std::string text;
    if (!readText(path, lex.file(), t.line, maxFileBytes, text))
    {
        if (optional)
            return;
        fatalIn(lex.file(), t.line, "cannot open included file '" + path.string() + "'");
    }
    bytesRead_ += text.size();
    if (bytesRead_ > maxTotalBytes)
        fatalIn(lex.file(), t.line, "with '" + path.string() + "' the dictionary and its included files exceed "
                                        + megabytes(maxTotalBytes));

    chain_.push_back({path.string(), id, 0});
    Lexer sub(text, path.string());
    // Included entries land in the including scope; a '}' there is an error.
    parseEntries(sub, dict, true, path.parent_path());
    chain_.pop_back();
}

// $name: outwards from `scope`; $:a.b: from the top; $..a: from the parent only.
const Entry* DictionaryParser::lookupVariable(const Dictionary& scope, const std::string& name)
{
    if (name[0] == ':')
    {
        const Dictionary* top = &scope;
        while (top->parent_)
            top = top->parent_;
        return descend(*top, name, 1);
    }
    if (name[0] == '.')
    {
        const std::size_t dots = name.find_first_not_of('.');
        if (dots == std::string::npos)
            return nullptr;
        const Dictionary* s = &scope;
        for (std::size_t k = 1; k < dots && s; ++k)
            s = s->parent_;
        return s ? descend(*s, name, dots) : nullptr;
    }
    for (const Dictionary* s = &scope; s; s = s->parent_)
        if (const Entry* e = descend(*s, name, 0))
            return e;
    return nullptr;
}

int DictionaryParser::depthOf(const Dictionary& dict, std::size_t& values)
{
    int depth = 0;
    for (const Entry& e : dict.entries_)
    {
        ++values;
        if (e.isDict())
            depth = std::max(depth, 1 + depthOf(*e.dict, values));
        else
            for (const Token& t : e.tokens)
                depth = std::max(depth, tokenDepth(t, values));
    }
    return depth;
}

void DictionaryParser::chargeExpansion(const Lexer& lex, int line, const std::string& variable, std::size_t values,
                                       int depth)
{
    expanded_ += values;
    if (expanded_ > maxExpandedValues)
        fatalIn(lex.file(), line, "substitutions expand to more than " + std::to_string(maxExpandedValues)
                                      + " values (at '$" + variable + "'): do they copy each other over and over?");
    if (depth_ + depth > maxNesting)
        fatalIn(lex.file(), line, "nesting deeper than " + std::to_string(maxNesting)
                                      + " levels of '{' and '(' once '$" + variable + "' is substituted");
}

// `$dict;` as an entry: the referenced dictionary's entries are merged here.
void DictionaryParser::mergeVariable(Lexer& lex, Dictionary& dict, const RawToken& t)
{
    const Entry* e = lookupVariable(dict, t.text);
    if (!e)
        fatalIn(lex.file(), t.line, "undefined variable '$" + t.text + "'");
    if (!e->isDict())
        fatalIn(lex.file(), t.line, "'$" + t.text + "' is not a dictionary, so it cannot stand as an entry");
    const RawToken semi = lex.next();
    if (!(semi.type == RawToken::Type::punct && semi.punct == ';'))
        fatalIn(lex.file(), t.line, "missing ';' after '$" + t.text + "'");
    std::size_t values = 0;
    const int depth = depthOf(*e->dict, values);
    chargeExpansion(lex, t.line, t.text, values, depth);
    Dictionary copy = *e->dict;     // copy first: `e` may live in `dict` itself
    for (Entry& sub : copy.entries_)
        add(dict, std::move(sub));
}

// `$name` in a value: the tokens it stands for.
void DictionaryParser::substitute(const Lexer& lex, const Dictionary& dict, const RawToken& t, std::vector<Token>& out)
{
    const Entry* e = lookupVariable(dict, t.text);
    if (!e)
        fatalIn(lex.file(), t.line, "undefined variable '$" + t.text + "'");
    if (e->isDict())
        fatalIn(lex.file(), t.line, "'$" + t.text + "' is a dictionary and cannot be used in a value"
                                        " (to copy it, write `keyword { $" + t.text + "; }`)");
    std::size_t values = 0;
    int depth = 0;
    for (const Token& tok : e->tokens)
        depth = std::max(depth, tokenDepth(tok, values));
    chargeExpansion(lex, t.line, t.text, values, depth);
    for (Token tok : e->tokens)
    {
        tok.line = t.line;
        out.push_back(std::move(tok));
    }
}

void DictionaryParser::add(Dictionary& dict, Entry e)
{
    if (e.dict)
        e.dict->parent_ = &dict;
    const auto found = dict.index_.find(e.keyword);
    if (found == dict.index_.end())
    {
        dict.index_.emplace(e.keyword, dict.entries_.size());
        dict.entries_.push_back(std::move(e));
        return;
    }
    Entry& old = dict.entries_[found->second];
    if (old.isDict() && e.isDict())
        for (Entry& sub : e.dict->entries_)
            add(*old.dict, std::move(sub));
    else
        old = std::move(e);
}

} // namespace swf
