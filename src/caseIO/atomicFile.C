#include "atomicFile.H"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include <fcntl.h>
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

} // namespace

void writeAtomically(const fs::path& target, const std::function<void(std::ostream&)>& write)
{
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

// POSIX has no atomic exchange of two folders (rename() onto a non-empty folder fails).
// So: target -> target.old.<pid>, tmp -> target, then remove the old one. A crash at
// any point leaves either the old or the new complete folder under some name, never a
// half-written one under `target`; listTimes ignores the ".old.<pid>" and ".tmp" names
// since they do not parse as numbers.
void renameFolderAtomically(const fs::path& tmpFolder, const fs::path& target)
{
    std::error_code ec;
    if (!fs::is_directory(tmpFolder, ec))
        fatal("cannot move '" + tmpFolder.string() + "' to '" + target.string() + "': no such folder");

    syncTree(tmpFolder);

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
