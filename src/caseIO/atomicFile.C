#include "atomicFile.H"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include "error.H"

namespace swf {

namespace fs = std::filesystem;

namespace {

std::string pidSuffix() { return std::to_string(long(::getpid())); }

// Push a file's (or folder's) data to the disk, so that after the rename a power
// failure cannot leave the new name pointing at blocks never written. Best effort:
// a file system that refuses fsync on a folder is not an error.
void syncPath(const fs::path& path)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

void syncTree(const fs::path& folder)
{
    std::error_code ec;
    for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file(ec)) syncPath(it->path());
    syncPath(folder);
}

fs::path parentOrDot(const fs::path& p)
{
    return p.has_parent_path() ? p.parent_path() : fs::path(".");
}

// kill(pid, 0) fails with ESRCH only when no such process exists (EPERM: it exists).
bool processAlive(long pid)
{
    if (pid <= 0) return false;
    return ::kill(pid_t(pid), 0) == 0 || errno != ESRCH;
}

// "<base>.<kind>.<digits>" -> base and pid; false for any other name.
bool splitTemporary(const std::string& name, const std::string& kind, std::string& base, long& pid)
{
    const std::size_t dot = name.rfind('.');
    if (dot == std::string::npos || dot + 1 == name.size()) return false;
    for (std::size_t i = dot + 1; i < name.size(); ++i)
        if (name[i] < '0' || name[i] > '9') return false;
    const std::string marker = "." + kind;
    if (dot < marker.size() + 1 || name.compare(dot - marker.size(), marker.size(), marker) != 0) return false;
    base = name.substr(0, dot - marker.size());
    pid = std::strtol(name.c_str() + dot + 1, nullptr, 10);
    return true;
}

} // namespace

std::string temporarySuffix() { return ".tmp." + pidSuffix(); }

void removeStaleTemporaries(const fs::path& folder)
{
    std::error_code ec;
    std::vector<fs::path> entries;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
        entries.push_back(it->path());
    const long self = long(::getpid());
    for (const fs::path& p : entries)
    {
        const std::string name = p.filename().string();
        std::string base;
        long pid = 0;
        if (splitTemporary(name, "tmp", base, pid))
        {
            if (pid != self && !processAlive(pid)) fs::remove_all(p, ec);
        }
        else if (splitTemporary(name, "old", base, pid) && pid != self && !processAlive(pid))
        {
            const fs::path current = folder / base;
            if (fs::exists(fs::symlink_status(current, ec)))
                fs::remove_all(p, ec);
            else
                fs::rename(p, current, ec);     // the previous version is the only complete one
        }
    }
}

void writeAtomically(const fs::path& target, const std::function<void(std::ostream&)>& write)
{
    removeStaleTemporaries(parentOrDot(target));
    const fs::path tmp = parentOrDot(target) / (target.filename().string() + ".tmp." + pidSuffix());
    auto discard = [&] {
        std::error_code ec;
        fs::remove(tmp, ec);
    };

    {
        std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
        if (!os)
            fatal("cannot write '" + target.string() + "': cannot create '" + tmp.string()
                  + "': " + std::strerror(errno));
        try
        {
            write(os);
        }
        catch (const FatalError&)
        {
            os.close();
            discard();
            throw;
        }
        catch (const std::exception& e)
        {
            os.close();
            discard();
            fatal("cannot write '" + target.string() + "': " + e.what());
        }
        catch (...)
        {
            os.close();
            discard();
            throw;
        }
        os.close();
        if (os.fail())
        {
            discard();
            fatal("cannot write '" + target.string() + "' (disk full or I/O error?); the previous"
                  " file, if any, is unchanged");
        }
    }

    syncPath(tmp);
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec)
    {
        discard();
        fatal("cannot write '" + target.string() + "': renaming '" + tmp.string() + "' onto it failed: "
              + ec.message());
    }
    syncPath(parentOrDot(target));
}

// rename() cannot replace a non-empty folder. Linux exchanges two folders atomically
// (renameat2 RENAME_EXCHANGE): `target` always names a complete folder, and the old one,
// left under the temporary name, is removed. Where the file system cannot exchange,
// POSIX: target -> target.old.<pid>, tmp -> target, then remove the old one. A crash at
// any point leaves either the old or the new complete folder under some name, never a
// half-written one under `target` (removeStaleTemporaries puts a lone .old back);
// listTimes ignores the ".old.<pid>" and ".tmp" names since they do not parse as numbers.
void renameFolderAtomically(const fs::path& tmpFolder, const fs::path& target)
{
    std::error_code ec;
    if (!fs::is_directory(tmpFolder, ec))
        fatal("cannot move '" + tmpFolder.string() + "' to '" + target.string() + "': no such folder");

    removeStaleTemporaries(parentOrDot(target));
    syncTree(tmpFolder);

    if (fs::is_directory(fs::symlink_status(target, ec)) &&
        ::renameat2(AT_FDCWD, tmpFolder.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0)
    {
        syncPath(parentOrDot(target));
        fs::remove_all(tmpFolder, ec);     // the previous version
        if (ec)
            fatal("'" + target.string() + "' was replaced, but its previous version, now '" + tmpFolder.string()
                  + "', could not be removed: " + ec.message());
        return;
    }

    fs::path old;
    if (fs::exists(fs::symlink_status(target, ec)))
    {
        old = target;
        old += ".old." + pidSuffix();
        fs::remove_all(old, ec);   // left over from an earlier crash of a process with this pid
        fs::rename(target, old, ec);
        if (ec)
            fatal("cannot replace '" + target.string() + "': renaming it to '" + old.string()
                  + "' failed: " + ec.message());
    }

    fs::rename(tmpFolder, target, ec);
    if (ec)
    {
        const std::string why = ec.message();
        if (!old.empty())
        {
            std::error_code back;
            fs::rename(old, target, back);   // put the previous one back
        }
        fatal("cannot move '" + tmpFolder.string() + "' to '" + target.string() + "': " + why);
    }
    syncPath(parentOrDot(target));

    if (!old.empty())
    {
        fs::remove_all(old, ec);
        if (ec)
            fatal("'" + target.string() + "' was replaced, but its previous version '" + old.string()
                  + "' could not be removed: " + ec.message());
    }
}

} // namespace swf
