#include "dictionaryConverter.H"

#include <cmath>
#include <limits>

namespace swf {

namespace {

bool single(TokenSpan v, Token::Kind k)
{
    return v.size() == 1 && v[0].kind == k;
}

// Only values the integer type holds: a cast of any other double is undefined.
template<class I> bool toInteger(TokenSpan v, I& out)
{
    double d;
    if (!DictionaryConverter<double>::from(v, d) || !dictionaryDetail::isIntegral(d))
        return false;
    // [min, 2^digits) is exact in double for every integer type here.
    if (d < static_cast<double>(std::numeric_limits<I>::min())
        || d >= std::ldexp(1.0, std::numeric_limits<I>::digits))
        return false;
    out = static_cast<I>(d);
    return true;
}

} // namespace

bool DictionaryConverter<double>::from(TokenSpan v, double& out)
{
    if (!single(v, Token::Kind::number))
        return false;
    out = v[0].number;
    return true;
}

bool DictionaryConverter<float>::from(TokenSpan v, float& out)
{
    double d;
    if (!DictionaryConverter<double>::from(v, d) || std::fabs(d) > double(std::numeric_limits<float>::max()))
        return false;
    out = static_cast<float>(d);
    return true;
}

bool DictionaryConverter<int>::from(TokenSpan v, int& out) { return toInteger(v, out); }

bool DictionaryConverter<long>::from(TokenSpan v, long& out) { return toInteger(v, out); }

bool DictionaryConverter<unsigned long>::from(TokenSpan v, unsigned long& out) { return toInteger(v, out); }

bool DictionaryConverter<bool>::from(TokenSpan v, bool& out)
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

bool DictionaryConverter<std::string>::from(TokenSpan v, std::string& out)
{
    if (v.size() != 1 || v[0].kind == Token::Kind::list)
        return false;
    out = v[0].kind == Token::Kind::number && v[0].text.empty() ? toString(v[0]) : v[0].text;
    return true;
}

} // namespace swf
