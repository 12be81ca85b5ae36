#pragma once
// The values of a dictionary entry: numbers, words, strings and (nested) lists,
// and their OpenFOAM spelling.

#include <string>
#include <vector>

namespace swf {

// A primitive value: number, word, string or list of values.
struct Token
{
    enum class Kind { number, word, string, list };
    Kind kind = Kind::word;
    double number = 0;          // Kind::number
    bool isInteger = false;     // number written without '.', 'e'
    std::string text;           // Kind::word / string (unquoted), and the original spelling of a number
    std::vector<Token> list;    // Kind::list
    int line = 0;

    static Token makeNumber(double v);
    static Token makeWord(std::string w);
    static Token makeString(std::string s);
    static Token makeList(std::vector<Token> items);
};

// Format a token or value list the OpenFOAM way ("(0 -9.81 0)", "1e-06", "word", "\"str\"").
std::string toString(const Token& t);
// Tokens separated by single spaces.
std::string joinTokens(const std::vector<Token>& tokens);

namespace dictionaryDetail {

// Integral doubles up to 2^53 (beyond that a double is not an exact integer spelling).
bool isIntegral(double v);
std::string formatNumber(double v, bool isInteger);
std::string quote(const std::string& s);
bool isWordChar(char c);
// A word that is wholly a number; "inf"/"nan" stay words, as in OpenFOAM.
bool parseNumber(const std::string& w, double& value, bool& isInteger);

} // namespace dictionaryDetail

} // namespace swf
