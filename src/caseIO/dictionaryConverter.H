#pragma once
// Conversion of an entry's values to the C++ types that Dictionary::get<T> reads.
//
// One specialisation of DictionaryConverter per type gives
//   what      the expected value, for messages ("a number")
//   listOf    a list of them, for the messages of std::vector<T> ("a list of numbers (a b ...)")
//   from(values, out)   false when the values do not spell a T
// A type with no specialisation does not compile with get<T>. Supported: double, float,
// int, long, std::size_t, bool, std::string, std::array<double, N>, and std::vector of
// any of these.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "dictionaryToken.H"

namespace swf {

template<class T> struct DictionaryConverter;

using TokenSpan = std::span<const Token>;

template<> struct DictionaryConverter<double>
{
    static constexpr const char* what = "a number";
    static constexpr const char* listOf = "a list of numbers (a b ...)";
    static bool from(TokenSpan values, double& out);
};

template<> struct DictionaryConverter<float>
{
    static constexpr const char* what = "a number within float range";
    static constexpr const char* listOf = "a list of numbers (a b ...)";
    static bool from(TokenSpan values, float& out);
};

// Integers accept integral values however they are spelt ("1e6" particles is fine).
template<> struct DictionaryConverter<int>
{
    static constexpr const char* what = "an integer";
    static constexpr const char* listOf = "a list of integers (a b ...)";
    static bool from(TokenSpan values, int& out);
};

template<> struct DictionaryConverter<long>
{
    static constexpr const char* what = "an integer";
    static constexpr const char* listOf = "a list of integers (a b ...)";
    static bool from(TokenSpan values, long& out);
};

template<> struct DictionaryConverter<unsigned long>
{
    static constexpr const char* what = "a non-negative integer";
    static constexpr const char* listOf = "a list of non-negative integers (a b ...)";
    static bool from(TokenSpan values, unsigned long& out);
};

template<> struct DictionaryConverter<bool>
{
    static constexpr const char* what = "a switch (true/false, on/off, yes/no)";
    static constexpr const char* listOf = "a list of switches (a b ...)";
    static bool from(TokenSpan values, bool& out);
};

template<> struct DictionaryConverter<std::string>
{
    static constexpr const char* what = "a word or a \"string\"";
    static constexpr const char* listOf = "a list of words (a b ...)";
    static bool from(TokenSpan values, std::string& out);
};

template<std::size_t N> struct DictionaryConverter<std::array<double, N>>
{
    static constexpr const char* what = N == 2 ? "a vector (x y)" : N == 3 ? "a vector (x y z)" : "a list of numbers";
    static constexpr const char* listOf = N == 2 ? "a list of points ((x y) ...)"
                                        : N == 3 ? "a list of points ((x y z) ...)"
                                                 : "a list of lists of numbers";
    static bool from(TokenSpan values, std::array<double, N>& out)
    {
        if (values.size() != 1 || values[0].kind != Token::Kind::list || values[0].list.size() != N)
            return false;
        for (std::size_t k = 0; k < N; ++k)
            if (!DictionaryConverter<double>::from(TokenSpan(&values[0].list[k], 1), out[k]))
                return false;
        return true;
    }
};

template<class E> struct DictionaryConverter<std::vector<E>>
{
    static constexpr const char* what = DictionaryConverter<E>::listOf;
    static constexpr const char* listOf = "a list of lists ((...) ...)";
    static bool from(TokenSpan values, std::vector<E>& out)
    {
        if (values.size() != 1 || values[0].kind != Token::Kind::list)
            return false;
        out.clear();
        out.reserve(values[0].list.size());
        for (const Token& item : values[0].list)
        {
            E e{};
            if (!DictionaryConverter<E>::from(TokenSpan(&item, 1), e))
                return false;
            out.push_back(std::move(e));
        }
        return true;
    }
};

} // namespace swf
