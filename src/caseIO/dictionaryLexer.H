#pragma once
// The dictionary lexer (internal to the dictionary library): splits a file's text into
// punctuation, words, strings, $variables and #directives, skipping // and /* */
// comments and counting lines for the messages.

#include <cstddef>
#include <string>

namespace swf {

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
    // A $name longer than this is refused: names are keywords, and a long one would
    // make the scoped look-up of its dotted parts slow.
    static constexpr std::size_t maxVariableLength = 256;

    // `text` must outlive the lexer.
    Lexer(const std::string& text, std::string fileName) : text_(text), file_(std::move(fileName)) {}

    const std::string& file() const { return file_; }
    const RawToken& peek();
    RawToken next();

private:
    const std::string& text_;
    std::string file_;
    std::size_t pos_ = 0;
    int line_ = 1;
    RawToken peeked_;
    bool hasPeeked_ = false;

    bool at(std::size_t i, char c) const { return i < text_.size() && text_[i] == c; }
    void skipSpaceAndComments();
    std::string readWord();
    std::string readString();
    RawToken lex();
};

} // namespace swf
