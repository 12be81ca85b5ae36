#pragma once
// Atomic writes: write to a temporary in the same folder, flush, then rename over
// the target, so a crash never leaves a half-written file.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

namespace swf {

// Calls write(stream) on a temporary next to `target`, then renames it to `target`.
// Throws FatalError naming the file if anything fails (the target is left untouched).
void writeAtomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write);

// Renames a fully written temporary folder into place (replacing an existing `target`).
void renameFolderAtomically(const std::filesystem::path& tmpFolder, const std::filesystem::path& target);

// What a killed writer left in `folder`: "<name>.tmp.<pid>" (a file or folder being
// written) is removed, "<name>.old.<pid>" (the previous version of a replaced folder) is
// removed when <name> exists and renamed back to <name> when it does not (the kill came
// between the two renames). Only names of processes no longer alive are touched.
// Best effort: never throws. Both writers above call it on their folder first.
void removeStaleTemporaries(const std::filesystem::path& folder);

// The suffix of this process's temporaries: ".tmp.<pid>".
std::string temporarySuffix();

} // namespace swf
