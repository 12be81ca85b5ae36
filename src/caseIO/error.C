#include "error.H"

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <new>
#include <sstream>

namespace swf {

void fatal(const std::string& message)
{
    throw FatalError(message);
}

void fatalIn(const std::string& file, int line, const std::string& message)
{
    std::string where = file;
    if (line > 0)
        where += ':' + std::to_string(line);
    throw FatalError(where.empty() ? message : where + ": " + message);
}

std::string shortNumber(double v)
{
    std::ostringstream os;
    os.precision(6);
    os << v;
    return os.str();
}

std::string exceptionMessage(const std::exception& e)
{
    std::string m = e.what();
    if (dynamic_cast<const FatalError*>(&e)) return m;
    if (dynamic_cast<const std::bad_alloc*>(&e))
        m = "out of memory (" + m + "): the case needs more memory than the machine can give";
    else if (dynamic_cast<const std::filesystem::filesystem_error*>(&e))
        m = "file system: " + m;
    else
        m = "unexpected error: " + m;
    // One line, whatever the library put in its message.
    for (char& c : m)
        if (c == '\n' || c == '\r') c = ' ';
    return m;
}

namespace {

// Levenshtein distance with two rolling rows: keywords are short, so O(n*m) is fine.
std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t substitution = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, substitution});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

} // namespace

std::string nearestWord(const std::string& word, const std::vector<std::string>& candidates,
                        std::size_t maxDistance)
{
    // Beyond this a "did you mean" hint is more confusing than helpful.
    if (maxDistance == 0) maxDistance = std::max<std::size_t>(2, word.size() / 3);
    std::string best;
    std::size_t bestDistance = maxDistance + 1;
    for (const auto& c : candidates)
    {
        const std::size_t d = editDistance(word, c);
        if (d < bestDistance)
        {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

} // namespace swf
