#pragma once
// Atomic writes: write to a temporary in the same folder, flush, then rename over
// the target, so a crash never leaves a half-written file.

#include <filesystem>
#include <functional>
#include <iosfwd>

namespace swf {

// Calls write(stream) on a temporary next to `target`, then renames it to `target`.
// Throws FatalError naming the file if anything fails (the target is left untouched).
void writeAtomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write);

// Renames a fully written temporary folder into place (replacing an existing `target`).
void renameFolderAtomically(const std::filesystem::path& tmpFolder, const std::filesystem::path& target);

} // namespace swf
