#include "dictionaryLexer.H"

#include <cctype>

#include "dictionaryToken.H"
#include "error.H"

namespace swf {

using dictionaryDetail::isWordChar;

const RawToken& Lexer::peek()
{
    if (!hasPeeked_)
    {
        peeked_ = lex();
        hasPeeked_ = true;
    }
    return peeked_;
}

RawToken Lexer::next()
{
    peek();
    hasPeeked_ = false;
    return std::move(peeked_);
}

void Lexer::skipSpaceAndComments()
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
std::string Lexer::readWord()
{
    const std::size_t start = pos_;
    while (pos_ < text_.size() && isWordChar(text_[pos_])
           && !(text_[pos_] == '/' && (at(pos_ + 1, '/') || at(pos_ + 1, '*'))))
        ++pos_;
    return text_.substr(start, pos_ - start);
}

RawToken Lexer::lex()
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
        if (t.text.size() > maxVariableLength)
            fatalIn(file_, line_, "variable name '$" + t.text.substr(0, 40) + "...' is longer than "
                                      + std::to_string(maxVariableLength) + " characters");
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
std::string Lexer::readString()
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

} // namespace swf
