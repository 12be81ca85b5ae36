// Entries, sub-dictionaries and lists; the expansions are in dictionaryExpansion.C.

#include "dictionaryParser.H"

namespace swf {

namespace {

bool isNumberWord(const RawToken& t)
{
    double d;
    bool i;
    return t.type == RawToken::Type::word && dictionaryDetail::parseNumber(t.text, d, i);
}

} // namespace

DictionaryParser::DictionaryParser(const std::string& sourceName, const std::filesystem::path& file)
{
    Include top;
    top.name = sourceName;
    if (!file.empty())
    {
        std::error_code ec;
        top.id = std::filesystem::weakly_canonical(file, ec);
        if (ec)
            top.id = file.lexically_normal();
    }
    chain_.push_back(std::move(top));
}

void DictionaryParser::parseTop(const std::string& text, Dictionary& dict, const std::filesystem::path& includeDir)
{
    bytesRead_ += text.size();
    Lexer lex(text, chain_.front().name);
    parseEntries(lex, dict, true, includeDir);
}

void DictionaryParser::open(const Lexer& lex, int line)
{
    if (++depth_ > maxNesting)
        fatalIn(lex.file(), line, "nesting deeper than " + std::to_string(maxNesting)
                                      + " levels of '{' and '(': is this file complete and intended?");
}

// Entries into `dict` until the closing '}' (or the end, at the top of a file).
void DictionaryParser::parseEntries(Lexer& lex, Dictionary& dict, bool fileTop, const std::filesystem::path& includeDir)
{
    using Type = RawToken::Type;
    while (true)
    {
        RawToken t = lex.next();
        if (t.type == Type::end)
        {
            if (!fileTop)
                fatalIn(lex.file(), dict.startLine_, "missing '}' for dictionary '" + dict.name_ + "' opened here");
            return;
        }
        if (t.type == Type::punct && t.punct == '}')
        {
            if (fileTop)
                fatalIn(lex.file(), t.line, "unbalanced '}': no dictionary is open here");
            return;
        }
        if (t.type == Type::punct)
            fatalIn(lex.file(), t.line, std::string("unexpected '") + t.punct + "' where a keyword was expected");

        if (t.type == Type::directive)
            include(lex, dict, t, includeDir);
        else if (t.type == Type::variable)
            mergeVariable(lex, dict, t);
        else
            entry(lex, dict, t, fileTop, includeDir);
    }
}

void DictionaryParser::entry(Lexer& lex, Dictionary& dict, const RawToken& key, bool fileTop,
                             const std::filesystem::path& includeDir)
{
    using Type = RawToken::Type;
    Entry e;
    e.keyword = key.text;
    e.line = key.line;
    e.file = lex.file();

    const RawToken& p = lex.peek();
    if (p.type == Type::punct && p.punct == '{')
    {
        open(lex, p.line);
        auto sub = std::make_shared<Dictionary>();
        sub->name_ = key.text;
        sub->fileName_ = lex.file();
        sub->startLine_ = p.line;
        sub->parent_ = &dict;
        lex.next();
        parseEntries(lex, *sub, false, includeDir);
        close();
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
        const bool endOfValue = n.type == Type::end
            || (n.type == Type::punct && (n.punct == '}' || n.punct == '{'))
            // A keyword-like token opening a new line after a value: the ';' was forgotten.
            || (!e.tokens.empty() && n.line > lastLine
                && (n.type == Type::word || n.type == Type::variable || n.type == Type::directive)
                && !isNumberWord(n));
        if (endOfValue)
            fatalIn(lex.file(), e.line, "missing ';' after entry '" + e.keyword + "'");
        if (n.type == Type::punct && n.punct == ';')
        {
            lex.next();
            break;
        }
        RawToken t = lex.next();
        lastLine = t.line;
        if (t.type == Type::punct && t.punct == ')')
            fatalIn(lex.file(), t.line, "unbalanced ')' in entry '" + e.keyword + "'");
        if (t.type == Type::directive)
            fatalIn(lex.file(), t.line, "directive '#" + t.text + "' inside the value of '" + e.keyword + "'");
        value(lex, dict, t, e.tokens, lastLine);
    }
    if (e.tokens.empty())
        fatalIn(lex.file(), e.line, "entry '" + e.keyword + "' has no value");
    add(dict, std::move(e));
}

// One value token (or the tokens a $variable stands for) appended to `out`.
void DictionaryParser::value(Lexer& lex, Dictionary& dict, const RawToken& t, std::vector<Token>& out, int& lastLine)
{
    using Type = RawToken::Type;
    switch (t.type)
    {
    case Type::word:
    {
        Token tok;
        if (dictionaryDetail::parseNumber(t.text, tok.number, tok.isInteger))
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
        substitute(lex, dict, t, out);
        return;
    case Type::punct:
        if (t.punct == '(')
        {
            open(lex, t.line);
            Token list = Token::makeList({});
            list.line = t.line;
            while (true)
            {
                RawToken n = lex.next();
                if (n.type == Type::punct && n.punct == ')')
                    break;
                if (n.type == Type::end || n.type == Type::directive || (n.type == Type::punct && n.punct != '('))
                    fatalIn(lex.file(), t.line, "unbalanced '(': list opened here has no closing ')'");
                lastLine = n.line;
                value(lex, dict, n, list.list, lastLine);
            }
            close();
            out.push_back(std::move(list));
            return;
        }
        break;
    default:
        break;
    }
    fatalIn(lex.file(), t.line, "unexpected token '" + t.text + "'");
}

} // namespace swf
