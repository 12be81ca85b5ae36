#include "dictionary.H"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <ostream>
#include <random>
#include <sstream>
#include <system_error>
#include <type_traits>

namespace swf {

// ---------------------------------------------------------------------------------
// Tokens
// ---------------------------------------------------------------------------------

namespace {

// Integral doubles up to 2^53 are written without a decimal point; beyond that
// the fixed-notation spelling would suggest precision the double does not have.
bool isIntegral(double v)
{
    return std::isfinite(v) && std::trunc(v) == v && std::fabs(v) <= 9007199254740992.0;
}

std::string formatNumber(double v, bool isInteger)
{
    char buf[400];
    // Shortest spelling that reads back bit-identical; fixed for integers so they
    // stay integers ("100000", not "1e+05").
    const auto res = (isInteger && isIntegral(v))
        ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
        : std::to_chars(buf, buf + sizeof buf, v);
    std::string s(buf, res.ptr);
    // A non-integer that happens to be integral keeps a '.' so it reads back as one.
    if (!isInteger && std::isfinite(v) && s.find_first_of(".eE") == std::string::npos)
        s += ".0";
    return s;
}

// Quoted the way OpenFOAM writes strings: only an unescaped '"' gets a backslash,
// other backslashes are kept literally (OpenFOAM's reader keeps them too).
std::string quote(const std::string& s)
{
    std::string out = "\"";
    bool escaped = false;
    for (const char c : s)
    {
        if (c == '\\')
            escaped = !escaped;
        else
        {
            if (c == '"' && !escaped)
                out += '\\';
            escaped = false;
        }
        out += c;
    }
    return out + '"';
}

bool isWordChar(char c)
{
    return !std::isspace(static_cast<unsigned char>(c)) && c != ';' && c != '{' && c != '}'
        && c != '(' && c != ')' && c != '"' && c != '[' && c != ']';
}

// Parses a word as a number if all of it is one. "inf"/"nan" stay words: OpenFOAM
// does not read them as numbers either.
bool parseNumber(const std::string& w, double& value, bool& isInteger)
{
    std::size_t start = (!w.empty() && (w[0] == '+' || w[0] == '-')) ? 1 : 0;
    if (start >= w.size() || !(std::isdigit(static_cast<unsigned char>(w[start])) || w[start] == '.'))
        return false;
    // from_chars does not accept a leading '+'.
    const char* first = w.data() + (w[0] == '+' ? 1 : 0);
    const char* last = w.data() + w.size();
    const auto res = std::from_chars(first, last, value);
    if (res.ec == std::errc::result_out_of_range)
        return false;
    if (res.ec != std::errc() || res.ptr != last)
        return false;
    isInteger = w.find_first_of(".eE") == std::string::npos;
    return true;
}

} // namespace

Token Token::makeNumber(double v)
{
    Token t;
    t.kind = Kind::number;
    t.number = v;
    t.isInteger = isIntegral(v);
    t.text = formatNumber(v, t.isInteger);
    return t;
}

Token Token::makeWord(std::string w)
{
    Token t;
    t.kind = Kind::word;
    t.text = std::move(w);
    return t;
}

Token Token::makeString(std::string s)
{
    Token t;
    t.kind = Kind::string;
    t.text = std::move(s);
    return t;
}

Token Token::makeList(std::vector<Token> items)
{
    Token t;
    t.kind = Kind::list;
    t.list = std::move(items);
    return t;
}

std::string toString(const Token& t)
{
    switch (t.kind)
    {
    case Token::Kind::number:
        return formatNumber(t.number, t.isInteger);
    case Token::Kind::string:
        return quote(t.text);
    case Token::Kind::word:
    {
        // A word that would not read back as the same word is quoted.
        if (t.text == "[" || t.text == "]")
            return t.text;
        const bool plain = !t.text.empty()
            && std::all_of(t.text.begin(), t.text.end(), isWordChar)
            && t.text.find("//") == std::string::npos && t.text.find("/*") == std::string::npos
            && t.text[0] != '$' && t.text[0] != '#';
        double d;
        bool i;
        return plain && !parseNumber(t.text, d, i) ? t.text : quote(t.text);
    }
    case Token::Kind::list:
    {
        std::string s = "(";
        for (std::size_t k = 0; k < t.list.size(); ++k)
        {
            if (k)
                s += ' ';
            s += toString(t.list[k]);
        }
        return s + ")";
    }
    }
    return {};
}

namespace {

std::string joinTokens(const std::vector<Token>& tokens)
{
    std::string s;
    for (std::size_t k = 0; k < tokens.size(); ++k)
    {
        if (k)
            s += ' ';
        s += toString(tokens[k]);
    }
    return s;
}

// ---------------------------------------------------------------------------------
// Lexer
// ---------------------------------------------------------------------------------

struct RawToken
{
    enum class Type { end, punct, word, string, variable, directive };
    Type type = Type::end;
    char punct = 0;
    std::string text;
    int line = 0;
};

class Lexer
{
public:
    Lexer(const std::string& text, std::string fileName)
        : text_(text), file_(std::move(fileName)) {}

    const std::string& file() const { return file_; }

    const RawToken& peek()
    {
        if (!hasPeeked_)
        {
            peeked_ = lex();
            hasPeeked_ = true;
        }
        return peeked_;
    }

    RawToken next()
    {
        peek();
        hasPeeked_ = false;
        return std::move(peeked_);
    }

private:
    const std::string& text_;
    std::string file_;
    std::size_t pos_ = 0;
    int line_ = 1;
    RawToken peeked_;
    bool hasPeeked_ = false;

    bool at(std::size_t i, char c) const { return i < text_.size() && text_[i] == c; }

    void skipSpaceAndComments()
    {
        while (pos_ < text_.size())
        {
            const char c = text_[pos_];
            if (c == '\n')
            {
                ++line_;
                ++pos_;
            }
            else if (std::isspace(static_cast<unsigned char>(c)))
                ++pos_;
            else if (c == '/' && at(pos_ + 1, '/'))
            {
                while (pos_ < text_.size() && text_[pos_] != '\n')
                    ++pos_;
            }
            else if (c == '/' && at(pos_ + 1, '*'))
            {
                const int startLine = line_;
                pos_ += 2;
                while (pos_ < text_.size() && !(text_[pos_] == '*' && at(pos_ + 1, '/')))
                {
                    if (text_[pos_] == '\n')
                        ++line_;
                    ++pos_;
                }
                if (pos_ >= text_.size())
                    fatalIn(file_, startLine, "unterminated comment: '/*' has no closing '*/'");
                pos_ += 2;
            }
            else
                return;
        }
    }

    // Word characters, stopping before a comment that follows without a space.
    std::string readWord()
    {
        const std::size_t start = pos_;
        while (pos_ < text_.size() && isWordChar(text_[pos_])
               && !(text_[pos_] == '/' && (at(pos_ + 1, '/') || at(pos_ + 1, '*'))))
            ++pos_;
        return text_.substr(start, pos_ - start);
    }

    RawToken lex()
    {
        skipSpaceAndComments();
        RawToken t;
        t.line = line_;
        if (pos_ >= text_.size())
            return t;

        const char c = text_[pos_];
        if (c == ';' || c == '{' || c == '}' || c == '(' || c == ')')
        {
            t.type = RawToken::Type::punct;
            t.punct = c;
            ++pos_;
        }
        else if (c == '[' || c == ']')
        {
            // Dimension brackets: kept as words so "[0 1 -1 0 0 0 0]" survives a round trip.
            t.type = RawToken::Type::word;
            t.text = std::string(1, c);
            ++pos_;
        }
        else if (c == '"')
        {
            t.type = RawToken::Type::string;
            t.text = readString();
        }
        else if (c == '$')
        {
            t.type = RawToken::Type::variable;
            ++pos_;
            if (at(pos_, '{'))
            {
                const std::size_t close = text_.find('}', pos_);
                if (close == std::string::npos || text_.find('\n', pos_) < close)
                    fatalIn(file_, line_, "'${' has no closing '}'");
                t.text = text_.substr(pos_ + 1, close - pos_ - 1);
                pos_ = close + 1;
            }
            else
                t.text = readWord();
            if (t.text.empty())
                fatalIn(file_, line_, "'$' is not followed by a keyword");
        }
        else if (c == '#')
        {
            if (at(pos_ + 1, '{'))
                fatalIn(file_, line_, "'#{' code blocks are not supported");
            t.type = RawToken::Type::directive;
            ++pos_;
            t.text = readWord();
        }
        else
        {
            t.type = RawToken::Type::word;
            t.text = readWord();
        }
        return t;
    }

    // OpenFOAM's rules: '\"' is a quote, backslash-newline is a line continuation,
    // every other backslash is kept; a bare newline ends the string with an error.
    std::string readString()
    {
        const int startLine = line_;
        ++pos_;
        std::string s;
        bool escaped = false;
        while (pos_ < text_.size())
        {
            const char c = text_[pos_++];
            if (c == '"' || c == '\n')
            {
                if (!escaped)
                {
                    if (c == '"')
                        return s;
                    break;
                }
                s.pop_back();   // the backslash
                escaped = false;
                if (c == '\n')
                {
                    ++line_;
                    continue;
                }
            }
            else if (c == '\\')
                escaped = !escaped;
            else
                escaped = false;
            s += c;
        }
        fatalIn(file_, startLine, "unterminated string: '\"' has no closing '\"' on its line");
    }
};

} // namespace

// ---------------------------------------------------------------------------------
// Parser
// ---------------------------------------------------------------------------------

class DictionaryParser
{
public:
    // Parses entries into `dict` until the closing '}' (or the end, at the top of a file).
    static void parseEntries(Lexer& lex, Dictionary& dict, bool fileTop, int includeDepth,
                             const std::filesystem::path& includeDir)
    {
        while (true)
        {
            RawToken t = lex.next();
            using Type = RawToken::Type;
            if (t.type == Type::end)
            {
                if (!fileTop)
                    fatalIn(lex.file(), dict.startLine_,
                            "missing '}' for dictionary '" + dict.name_ + "' opened here");
                return;
            }
            if (t.type == Type::punct && t.punct == '}')
            {
                if (fileTop)
                    fatalIn(lex.file(), t.line, "unbalanced '}': no dictionary is open here");
                return;
            }
            if (t.type == Type::punct)
                fatalIn(lex.file(), t.line,
                        std::string("unexpected '") + t.punct + "' where a keyword was expected");

            if (t.type == Type::directive)
                directive(lex, dict, t, includeDepth, includeDir);
            else if (t.type == Type::variable)
                mergeVariable(lex, dict, t);
            else
                entry(lex, dict, t, fileTop, includeDepth, includeDir);
        }
    }

    static const Dictionary& root(const Dictionary& d)
    {
        const Dictionary* r = &d;
        while (r->parent_)
            r = r->parent_;
        return *r;
    }

    // Entry at a dotted path below `d`: an exact keyword (keywords may contain dots)
    // wins over descending into a sub-dictionary.
    static const Entry* descend(const Dictionary& d, const std::string& path)
    {
        if (const Entry* e = d.findEntry(path))
            return e;
        for (std::size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.', dot + 1))
        {
            const Entry* head = d.findEntry(path.substr(0, dot));
            if (head && head->isDict())
                if (const Entry* e = descend(*head->dict, path.substr(dot + 1)))
                    return e;
        }
        return nullptr;
    }

    // $name: outwards from `scope`; $:a.b: from the top; $..a: from the parent only.
    static const Entry* lookupVariable(const Dictionary& scope, const std::string& name)
    {
        if (name[0] == ':')
            return descend(root(scope), name.substr(1));
        if (name[0] == '.')
        {
            std::size_t dots = name.find_first_not_of('.');
            if (dots == std::string::npos)
                return nullptr;
            const Dictionary* s = &scope;
            for (std::size_t k = 1; k < dots && s; ++k)
                s = s->parent_;
            return s ? descend(*s, name.substr(dots)) : nullptr;
        }
        for (const Dictionary* s = &scope; s; s = s->parent_)
            if (const Entry* e = descend(*s, name))
                return e;
        return nullptr;
    }

    // OpenFOAM's default merge: a repeated keyword replaces the earlier value in its
    // place; two dictionaries of the same name merge recursively.
    static void add(Dictionary& dict, Entry e)
    {
        for (auto& old : dict.entries_)
        {
            if (old.keyword != e.keyword)
                continue;
            if (old.isDict() && e.isDict())
            {
                for (auto& sub : e.dict->entries_)
                    add(*old.dict, std::move(sub));
                old.dict->reparent();
            }
            else
                old = std::move(e);
            return;
        }
        dict.entries_.push_back(std::move(e));
    }

private:
    static void directive(Lexer& lex, Dictionary& dict, const RawToken& t, int includeDepth,
                          const std::filesystem::path& includeDir)
    {
        const bool optional = t.text == "includeIfPresent";
        if (t.text != "include" && !optional)
            fatalIn(lex.file(), t.line, "unsupported directive '#" + t.text + "'");
        const RawToken name = lex.next();
        if (name.type != RawToken::Type::string && name.type != RawToken::Type::word)
            fatalIn(lex.file(), t.line, "#" + t.text + " must be followed by a file name in quotes");
        if (includeDepth > 32)
            fatalIn(lex.file(), t.line, "#include nested too deeply (recursive include of '" + name.text + "'?)");

        std::filesystem::path path = name.text;
        if (path.is_relative())
            path = includeDir / path;
        std::ifstream in(path, std::ios::binary);
        if (!in)
        {
            if (optional)
                return;
            fatalIn(lex.file(), t.line, "cannot open included file '" + path.string() + "'");
        }
        std::ostringstream ss;
        ss << in.rdbuf();
        const std::string text = ss.str();
        Lexer sub(text, path.string());
        // Included entries land in the including scope; a '}' there is an error.
        parseEntries(sub, dict, true, includeDepth + 1, path.parent_path());
    }

    // `$dict;` as an entry: the referenced dictionary's entries are merged here.
    static void mergeVariable(Lexer& lex, Dictionary& dict, const RawToken& t)
    {
        const Entry* e = lookupVariable(dict, t.text);
        if (!e)
            fatalIn(lex.file(), t.line, "undefined variable '$" + t.text + "'");
        if (!e->isDict())
            fatalIn(lex.file(), t.line,
                    "'$" + t.text + "' is not a dictionary, so it cannot stand as an entry");
        const RawToken semi = lex.next();
        if (!(semi.type == RawToken::Type::punct && semi.punct == ';'))
            fatalIn(lex.file(), t.line, "missing ';' after '$" + t.text + "'");
        const Dictionary copy = *e->dict;   // copy first: `e` may live in `dict` itself
        for (const auto& sub : copy.entries_)
        {
            Entry c = sub;
            if (c.isDict())
                c.dict = std::make_shared<Dictionary>(*sub.dict);
            add(dict, std::move(c));
        }
        dict.reparent();
    }

    static void entry(Lexer& lex, Dictionary& dict, const RawToken& key, bool fileTop,
                      int includeDepth, const std::filesystem::path& includeDir)
    {
        Entry e;
        e.keyword = key.text;
        e.line = key.line;
        e.file = lex.file();

        const RawToken& p = lex.peek();
        if (p.type == RawToken::Type::punct && p.punct == '{')
        {
            auto sub = std::make_shared<Dictionary>();
            sub->name_ = key.text;
            sub->fileName_ = lex.file();
            sub->startLine_ = p.line;
            sub->parent_ = &dict;
            lex.next();
            parseEntries(lex, *sub, false, includeDepth, includeDir);
            e.dict = std::move(sub);
            // The header is kept apart; a FoamFile in an #include'd file is dropped,
            // as OpenFOAM does.
            if (fileTop && e.keyword == "FoamFile")
            {
                if (!dict.parent_ && !dict.header_)
                {
                    e.dict->parent_ = nullptr;
                    dict.header_ = std::move(e.dict);
                }
                return;
            }
            add(dict, std::move(e));
            return;
        }

        int lastLine = key.line;
        while (true)
        {
            const RawToken& n = lex.peek();
            const bool endOfValue = n.type == RawToken::Type::end
                || (n.type == RawToken::Type::punct && (n.punct == '}' || n.punct == '{'))
                // A keyword-like token opening a new line after a value: the ';' was forgotten.
                || (!e.tokens.empty() && n.line > lastLine
                    && (n.type == RawToken::Type::word || n.type == RawToken::Type::variable
                        || n.type == RawToken::Type::directive)
                    && !isNumberWord(n));
            if (endOfValue)
                fatalIn(lex.file(), e.line, "missing ';' after entry '" + e.keyword + "'");
            if (n.type == RawToken::Type::punct && n.punct == ';')
            {
                lex.next();
                break;
            }
            RawToken t = lex.next();
            lastLine = t.line;
            if (t.type == RawToken::Type::punct && t.punct == ')')
                fatalIn(lex.file(), t.line, "unbalanced ')' in entry '" + e.keyword + "'");
            if (t.type == RawToken::Type::directive)
                fatalIn(lex.file(), t.line, "directive '#" + t.text + "' inside the value of '" + e.keyword + "'");
            value(lex, dict, t, e.tokens, lastLine);
        }
        if (e.tokens.empty())
            fatalIn(lex.file(), e.line, "entry '" + e.keyword + "' has no value");
        add(dict, std::move(e));
    }

    static bool isNumberWord(const RawToken& t)
    {
        double d;
        bool i;
        return t.type == RawToken::Type::word && parseNumber(t.text, d, i);
    }

    // One value token (or the tokens a $variable stands for) appended to `out`.
    static void value(Lexer& lex, Dictionary& dict, const RawToken& t, std::vector<Token>& out, int& lastLine)
    {
        using Type = RawToken::Type;
        switch (t.type)
        {
        case Type::word:
        {
            Token tok;
            if (parseNumber(t.text, tok.number, tok.isInteger))
                tok.kind = Token::Kind::number;
            tok.text = t.text;
            tok.line = t.line;
            out.push_back(std::move(tok));
            return;
        }
        case Type::string:
        {
            Token tok = Token::makeString(t.text);
            tok.line = t.line;
            out.push_back(std::move(tok));
            return;
        }
        case Type::variable:
        {
            const Entry* e = lookupVariable(dict, t.text);
            if (!e)
                fatalIn(lex.file(), t.line, "undefined variable '$" + t.text + "'");
            if (e->isDict())
                fatalIn(lex.file(), t.line, "'$" + t.text + "' is a dictionary and cannot be used in a value"
                        " (to copy it, write `keyword { $" + t.text + "; }`)");
            for (Token tok : e->tokens)
            {
                tok.line = t.line;
                out.push_back(std::move(tok));
            }
            return;
        }
        case Type::punct:
            if (t.punct == '(')
            {
                Token list = Token::makeList({});
                list.line = t.line;
                while (true)
                {
                    RawToken n = lex.next();
                    if (n.type == Type::punct && n.punct == ')')
                        break;
                    if (n.type == Type::end || n.type == Type::directive
                        || (n.type == Type::punct && n.punct != '('))
                        fatalIn(lex.file(), t.line, "unbalanced '(': list opened here has no closing ')'");
                    lastLine = n.line;
                    value(lex, dict, n, list.list, lastLine);
                }
                out.push_back(std::move(list));
                return;
            }
            break;
        default:
            break;
        }
        fatalIn(lex.file(), t.line, "unexpected token '" + t.text + "'");
    }
};

// ---------------------------------------------------------------------------------
// Construction, copying
// ---------------------------------------------------------------------------------

Dictionary::Dictionary(const Dictionary& other)
    : entries_(other.entries_), fileName_(other.fileName_), name_(other.name_),
      startLine_(other.startLine_), parent_(nullptr), asked_(other.asked_),
      header_(other.header_ ? std::make_shared<Dictionary>(*other.header_) : nullptr)
{
    for (auto& e : entries_)
        if (e.dict)
            e.dict = std::make_shared<Dictionary>(*e.dict);
    reparent();
}

Dictionary::Dictionary(Dictionary&& other) noexcept
    : entries_(std::move(other.entries_)), fileName_(std::move(other.fileName_)),
      name_(std::move(other.name_)), startLine_(other.startLine_), parent_(nullptr),
      asked_(std::move(other.asked_)), header_(std::move(other.header_)),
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
        asked_ = std::move(other.asked_);
        header_ = std::move(other.header_);
        emptySubDicts_ = std::move(other.emptySubDicts_);
        // parent_ stays: this object keeps its place in its own tree.
        reparent();
    }
    return *this;
}

void Dictionary::reparent()
{
    for (auto& e : entries_)
        if (e.dict)
        {
            e.dict->parent_ = this;
            e.dict->reparent();
        }
    for (auto& [k, d] : emptySubDicts_)
        d->parent_ = this;
}

Dictionary Dictionary::parse(const std::string& text, const std::string& sourceName,
                             const std::filesystem::path& includeDir)
{
    Dictionary dict;
    dict.fileName_ = sourceName;
    Lexer lex(text, sourceName);
    DictionaryParser::parseEntries(lex, dict, true, 0, includeDir);
    dict.reparent();
    return dict;
}

Dictionary Dictionary::read(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in)
        fatal("cannot open dictionary file '" + file.string() + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    const auto dir = file.parent_path();
    return parse(ss.str(), file.string(), dir.empty() ? std::filesystem::path(".") : dir);
}

// ---------------------------------------------------------------------------------
// Look-up
// ---------------------------------------------------------------------------------

const Entry* Dictionary::findEntry(const std::string& keyword) const
{
    for (const auto& e : entries_)
        if (e.keyword == keyword)
            return &e;
    return nullptr;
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

} // namespace

const Dictionary& Dictionary::subDict(const std::string& keyword) const
{
    asked_.insert(keyword);
    const Entry* e = findEntry(keyword);
    if (!e)
        fatalIn(fileName_, startLine_, "sub-dictionary '" + keyword + "' is missing in " + describe(*this));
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

namespace {

// Conversion of an entry's tokens to T; `what` names the expected type in messages.
template<class T> struct Convert;

bool single(const std::vector<Token>& v, Token::Kind k)
{
    return v.size() == 1 && v[0].kind == k;
}

template<> struct Convert<double>
{
    static constexpr const char* what = "a number";
    static bool from(const std::vector<Token>& v, double& out)
    {
        if (!single(v, Token::Kind::number))
            return false;
        out = v[0].number;
        return true;
    }
};

template<> struct Convert<float>
{
    static constexpr const char* what = "a number";
    static bool from(const std::vector<Token>& v, float& out)
    {
        double d;
        if (!Convert<double>::from(v, d))
            return false;
        out = static_cast<float>(d);
        return true;
    }
};

// Integers accept integral values however they are spelt ("1e6" particles is fine).
template<class I> bool toInteger(const std::vector<Token>& v, I& out)
{
    double d;
    if (!Convert<double>::from(v, d) || !isIntegral(d))
        return false;
    if (d < static_cast<double>(std::numeric_limits<I>::min())
        || d > static_cast<double>(std::numeric_limits<I>::max()))
        return false;
    out = static_cast<I>(d);
    return true;
}

template<> struct Convert<int>
{
    static constexpr const char* what = "an integer";
    static bool from(const std::vector<Token>& v, int& out) { return toInteger(v, out); }
};

template<> struct Convert<long>
{
    static constexpr const char* what = "an integer";
    static bool from(const std::vector<Token>& v, long& out) { return toInteger(v, out); }
};

template<> struct Convert<unsigned long>
{
    static constexpr const char* what = "a non-negative integer";
    static bool from(const std::vector<Token>& v, unsigned long& out) { return toInteger(v, out); }
};

template<> struct Convert<bool>
{
    static constexpr const char* what = "a switch (true/false, on/off, yes/no)";
    static bool from(const std::vector<Token>& v, bool& out)
    {
        if (!single(v, Token::Kind::word))
            return false;
        const std::string& w = v[0].text;
        if (w == "true" || w == "on" || w == "yes")
            out = true;
        else if (w == "false" || w == "off" || w == "no")
            out = false;
        else
            return false;
        return true;
    }
};

template<> struct Convert<std::string>
{
    static constexpr const char* what = "a word or a \"string\"";
    static bool from(const std::vector<Token>& v, std::string& out)
    {
        if (v.size() != 1 || v[0].kind == Token::Kind::list)
            return false;
        out = v[0].kind == Token::Kind::number && v[0].text.empty() ? toString(v[0]) : v[0].text;
        return true;
    }
};

template<class E> struct Convert<std::vector<E>>
{
    static constexpr const char* what = std::is_same_v<E, double> ? "a list of numbers (a b ...)"
        : std::is_same_v<E, std::string>                          ? "a list of words (a b ...)"
        : std::is_same_v<E, std::array<double, 2>>                ? "a list of points ((x y) ...)"
                                                                  : "a list of points ((x y z) ...)";
    static bool from(const std::vector<Token>& v, std::vector<E>& out)
    {
        if (!single(v, Token::Kind::list))
            return false;
        out.clear();
        out.reserve(v[0].list.size());
        for (const Token& item : v[0].list)
        {
            E e;
            if (!Convert<E>::from({item}, e))
                return false;
            out.push_back(std::move(e));
        }
        return true;
    }
};

template<std::size_t N> struct Convert<std::array<double, N>>
{
    static constexpr const char* what = N == 2 ? "a vector (x y)" : "a vector (x y z)";
    static bool from(const std::vector<Token>& v, std::array<double, N>& out)
    {
        if (!single(v, Token::Kind::list) || v[0].list.size() != N)
            return false;
        for (std::size_t k = 0; k < N; ++k)
            if (!Convert<double>::from({v[0].list[k]}, out[k]))
                return false;
        return true;
    }
};

} // namespace

template<class T> T Dictionary::get(const std::string& keyword) const
{
    asked_.insert(keyword);
    const Entry* e = findEntry(keyword);
    if (!e)
        fatalIn(fileName_, startLine_, "keyword '" + keyword + "' is missing in " + describe(*this));
    if (e->isDict())
        fatalIn(e->file, e->line, "keyword '" + keyword + "': expected " + Convert<T>::what
                                      + ", found a sub-dictionary { ... }");
    T value{};
    if (!Convert<T>::from(e->tokens, value))
    {
        std::string found = joinTokens(e->tokens);
        if (found.size() > 60)
            found = found.substr(0, 57) + "...";
        fatalIn(e->file, e->line, "keyword '" + keyword + "': expected " + Convert<T>::what
                                      + ", found '" + found + "'");
    }
    return value;
}

template<class T> T Dictionary::getOrDefault(const std::string& keyword, const T& deflt) const
{
    asked_.insert(keyword);
    return findEntry(keyword) ? get<T>(keyword) : deflt;
}

#define SWF_DICTIONARY_GET(T) \
    template T Dictionary::get<T>(const std::string&) const; \
    template T Dictionary::getOrDefault<T>(const std::string&, const T&) const;

SWF_DICTIONARY_GET(double)
SWF_DICTIONARY_GET(float)
SWF_DICTIONARY_GET(int)
SWF_DICTIONARY_GET(long)
SWF_DICTIONARY_GET(unsigned long)
SWF_DICTIONARY_GET(bool)
SWF_DICTIONARY_GET(std::string)
SWF_DICTIONARY_GET(std::vector<double>)
SWF_DICTIONARY_GET(std::vector<std::string>)
using Point2 = std::array<double, 2>;
using Point3 = std::array<double, 3>;
SWF_DICTIONARY_GET(Point2)
SWF_DICTIONARY_GET(Point3)
SWF_DICTIONARY_GET(std::vector<Point2>)
SWF_DICTIONARY_GET(std::vector<Point3>)
#undef SWF_DICTIONARY_GET

static_assert(std::is_same_v<std::size_t, unsigned long>, "get<std::size_t> is instantiated as unsigned long");

namespace {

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

} // namespace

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
    for (auto& old : entries_)
        if (old.keyword == keyword)
        {
            e.line = old.line;
            old = std::move(e);
            return;
        }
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
    for (auto& old : entries_)
        if (old.keyword == keyword)
        {
            e.line = old.line;
            old = std::move(e);
            return d;
        }
    entries_.push_back(std::move(e));
    return d;
}

void Dictionary::remove(const std::string& keyword)
{
    std::erase_if(entries_, [&](const Entry& e) { return e.keyword == keyword; });
}

// ---------------------------------------------------------------------------------
// Writing
// ---------------------------------------------------------------------------------

namespace {

std::string keywordText(const std::string& k)
{
    return toString(Token::makeWord(k));
}

// Long lists of lists (points, regions) read better one item per line.
bool isLongListOfLists(const std::vector<Token>& tokens)
{
    return tokens.size() == 1 && tokens[0].kind == Token::Kind::list
        && std::all_of(tokens[0].list.begin(), tokens[0].list.end(),
                       [](const Token& t) { return t.kind == Token::Kind::list; })
        && joinTokens(tokens).size() > 72;
}

} // namespace

void Dictionary::write(std::ostream& os, int indent) const
{
    const std::string pad(4 * std::max(indent, 0), ' ');
    for (const auto& e : entries_)
    {
        const std::string key = keywordText(e.keyword);
        if (e.isDict())
        {
            os << pad << key << '\n' << pad << "{\n";
            e.dict->write(os, indent + 1);
            os << pad << "}\n";
            continue;
        }
        if (isLongListOfLists(e.tokens))
        {
            os << pad << key << '\n' << pad << "(\n";
            for (const Token& item : e.tokens[0].list)
                os << pad << "    " << toString(item) << '\n';
            os << pad << ");\n";
            continue;
        }
        // OpenFOAM aligns values at column 16.
        os << pad << key << std::string(key.size() < 15 ? 16 - key.size() : 1, ' ')
           << joinTokens(e.tokens) << ";\n";
    }
}

void Dictionary::writeFile(std::ostream& os, const std::string& objectName, const std::string& location) const
{
    os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
          "| sphWaveFoam: SPH numerical wave tank                                        |\n"
          "\\*---------------------------------------------------------------------------*/\n"
          "FoamFile\n{\n"
          "    version     2.0;\n"
          "    format      ascii;\n"
          "    class       dictionary;\n";
    if (!location.empty())
        os << "    location    " << quote(location) << ";\n";
    os << "    object      " << keywordText(objectName) << ";\n}\n"
          "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    write(os, 0);
    os << "\n// ************************************************************************* //\n";
}

void Dictionary::writeFile(const std::filesystem::path& file, const std::string& location) const
{
    // The temporary is in the target's folder so the rename cannot cross file systems.
    std::random_device rd;
    std::filesystem::path tmp = file;
    tmp += ".tmp" + std::to_string(rd());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
            fatal("cannot write '" + tmp.string() + "': check that the folder exists and is writable");
        writeFile(out, file.filename().string(), location);
        out.flush();
        if (!out)
        {
            out.close();
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            fatal("failed writing '" + tmp.string() + "' (disk full?)");
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec)
    {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        fatal("cannot rename '" + tmp.string() + "' to '" + file.string() + "': " + ec.message());
    }
}

Dictionary Dictionary::readRequired(const std::filesystem::path& file, const std::string& what)
{
    if (!std::filesystem::exists(file)) fatal("cannot find " + file.string() + " (" + what + ")");
    return read(file);
}

} // namespace swf
