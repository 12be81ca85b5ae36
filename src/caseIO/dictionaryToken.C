#include "dictionaryToken.H"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

namespace swf {

namespace dictionaryDetail {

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

bool parseNumber(const std::string& w, double& value, bool& isInteger)
{
    std::size_t start = (!w.empty() && (w[0] == '+' || w[0] == '-')) ? 1 : 0;
    if (start >= w.size() || !(std::isdigit(static_cast<unsigned char>(w[start])) || w[start] == '.'))
        return false;
    // from_chars does not accept a leading '+'.
    const char* first = w.data() + (w[0] == '+' ? 1 : 0);
    const char* last = w.data() + w.size();
    const auto res = std::from_chars(first, last, value);
    if (res.ec != std::errc() || res.ptr != last)
        return false;
    isInteger = w.find_first_of(".eE") == std::string::npos;
    return true;
}

} // namespace dictionaryDetail

using namespace dictionaryDetail;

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

namespace {

void append(std::string& s, const Token& t)
{
    switch (t.kind)
    {
    case Token::Kind::number:
        s += formatNumber(t.number, t.isInteger);
        return;
    case Token::Kind::string:
        s += quote(t.text);
        return;
    case Token::Kind::word:
    {
        // A word that would not read back as the same word is quoted.
        if (t.text == "[" || t.text == "]")
        {
            s += t.text;
            return;
        }
        const bool plain = !t.text.empty()
            && std::all_of(t.text.begin(), t.text.end(), isWordChar)
            && t.text.find("//") == std::string::npos && t.text.find("/*") == std::string::npos
            && t.text[0] != '$' && t.text[0] != '#';
        double d;
        bool i;
        s += plain && !parseNumber(t.text, d, i) ? t.text : quote(t.text);
        return;
    }
    case Token::Kind::list:
        s += '(';
        for (std::size_t k = 0; k < t.list.size(); ++k)
        {
            if (k)
                s += ' ';
            append(s, t.list[k]);
        }
        s += ')';
        return;
    }
}

} // namespace

std::string toString(const Token& t)
{
    std::string s;
    append(s, t);
    return s;
}

std::string joinTokens(const std::vector<Token>& tokens)
{
    std::string s;
    for (std::size_t k = 0; k < tokens.size(); ++k)
    {
        if (k)
            s += ' ';
        append(s, tokens[k]);
    }
    return s;
}

} // namespace swf
