#pragma once
// Errors that stop an application with a message a user can act on.
// Every message says where (file and line of the dictionary, or the file
// that is missing) and what to do.

#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace swf {

class FatalError : public std::runtime_error
{
public:
    explicit FatalError(const std::string& message) : std::runtime_error(message) {}
};

// Throws a FatalError; the message is prefixed with "file:line: " when a line is known (> 0).
[[noreturn]] void fatal(const std::string& message);
[[noreturn]] void fatalIn(const std::string& file, int line, const std::string& message);

// One line for an exception that reached an application's main: FatalError's own
// message, "out of memory" for std::bad_alloc, and the type's meaning for the others.
std::string exceptionMessage(const std::exception& e);

// v with 6 significant digits, as messages and logs print a number.
std::string shortNumber(double v);

// The candidate closest to `word` by edit distance, or "" if none is reasonably close
// (distance > maxDistance; 0: max(2, word.size()/3)). Used for "did you mean" hints.
std::string nearestWord(const std::string& word, const std::vector<std::string>& candidates,
                        std::size_t maxDistance = 0);

} // namespace swf
