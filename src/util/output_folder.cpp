#include "util/output_folder.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/atomic_file.h"
#include "util/files.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

// The process's umask, read without changing it (umask(2) can only set it, and for a moment that
// would be process-wide, under the feet of other threads creating files).
mode_t current_umask() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("Umask:", 0) == 0) return mode_t(std::strtoul(line.c_str() + 6, nullptr, 8));
    return 022;
}

bool is_leftover_temp(const std::string& name) {
    // ".NAME.tmp-XXXXXX", left by a process killed while it wrote (replace_file's six letters, or the
    // chart scripts' eight).
    const size_t at = name.rfind(".tmp-");
    return name.size() > 1 && name[0] == '.' && at != std::string::npos && at > 0 && name.size() - at >= 11;
}

// Throws unless every entry of the existing folder `dir` is one a run writes.
void check_owned(const fs::path& dir, const std::string& shown, const std::vector<std::string>& owned) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (std::find(owned.begin(), owned.end(), name) != owned.end() || is_leftover_temp(name)) continue;
        throw InputError(shown + ": holds " + name +
                         ", which this command does not write: give a new or empty folder (a run replaces the whole folder)");
    }
    if (ec) throw InputError(shown + ": cannot read folder (" + ec.message() + ")");
}

bool contains(const fs::path& outer, const fs::path& inner) {
    auto o = outer.begin(), i = inner.begin();
    for (; o != outer.end(); ++o, ++i)
        if (i == inner.end() || *o != *i) return false;
    return true;
}

} // namespace

OutputFolder stage_folder(const std::string& folder, const std::vector<std::string>& owned) {
    OutputFolder out;
    out.shown = folder;
    fs::path named = fs::path(folder).lexically_normal();
    if (!named.has_filename() && named.has_parent_path()) named = named.parent_path();  // "out/"
    out.target = follow_symlinks(named);
    std::error_code ec;
    const fs::path full = fs::weakly_canonical(fs::absolute(out.target, ec), ec);
    const fs::path cwd = fs::current_path(ec);
    if (full == full.root_path() || contains(full, cwd))
        throw InputError(folder + ": holds the working folder, which a run cannot replace: name a folder for its output");
    struct stat st {};
    const bool exists = ::stat(out.target.c_str(), &st) == 0;
    if (exists && !S_ISDIR(st.st_mode)) throw InputError(folder + ": is not a folder");
    if (exists) check_owned(out.target, folder, owned);
    const fs::path parent = out.target.parent_path().empty() ? fs::path(".") : out.target.parent_path();
    if (!exists) make_folder(parent);
    std::string stage = (parent / ("." + out.target.filename().string() + ".new-XXXXXX")).string();
    if (!::mkdtemp(stage.data()))
        throw InputError(folder + ": cannot create folder (" + std::string(std::strerror(errno)) + ", beside it)");
    out.stage = stage;
    // mkdtemp makes it 0700: as the folder was, or as create_directories would have made it.
    ::chmod(out.stage.c_str(), exists ? (st.st_mode & 07777) : (0777 & ~current_umask()));
    return out;
}

void commit_folder(OutputFolder& f, const std::vector<std::string>& owned) {
    struct stat st {};
    const bool exists = ::stat(f.target.c_str(), &st) == 0;
    if (exists) {
        if (!S_ISDIR(st.st_mode)) throw InputError(f.shown + ": is not a folder");
        check_owned(f.target, f.shown, owned);
    }
    if (!exists && ::rename(f.stage.c_str(), f.target.c_str()) == 0) {
        f.committed = true;
        return;
    }
    // Exchanged, the stage's name holds the old run, removed below.
    if (::renameat2(AT_FDCWD, f.stage.c_str(), AT_FDCWD, f.target.c_str(), RENAME_EXCHANGE) != 0) {
        if (errno != EINVAL && errno != ENOSYS)
            throw EnvironmentError(f.shown + ": cannot replace it with the new run: " + std::strerror(errno));
        // No exchange on this file system: the old run moves aside, then the new one takes its name.
        std::string aside = (f.stage.parent_path() / ("." + f.target.filename().string() + ".old-XXXXXX")).string();
        if (!::mkdtemp(aside.data()) || ::rename(f.target.c_str(), aside.c_str()) != 0)
            throw EnvironmentError(f.shown + ": cannot move the old run aside: " + std::strerror(errno));
        if (::rename(f.stage.c_str(), f.target.c_str()) != 0) {
            const int error = errno;
            ::rename(aside.c_str(), f.target.c_str());
            throw EnvironmentError(f.shown + ": cannot replace it with the new run: " + std::strerror(error));
        }
        f.stage = aside;
    }
    f.committed = true;
    std::error_code ec;
    fs::remove_all(f.stage, ec);
    if (ec) std::fprintf(stderr, "shadelab: the old run's files are left in %s (%s)\n", f.stage.c_str(), ec.message().c_str());
    // The renames are durable once the folder above is.
    const int dir = ::open(f.target.parent_path().empty() ? "." : f.target.parent_path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

void discard_folder(OutputFolder& f) noexcept {
    if (f.committed || f.stage.empty()) return;
    std::error_code ec;
    fs::remove_all(f.stage, ec);
    f.stage.clear();
}

std::string shown_message(const OutputFolder& f, std::string message) {
    const std::string from = f.stage.string(), to = f.target.string();
    if (from.empty()) return message;
    for (size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size()))
        message.replace(at, from.size(), to);
    return message;
}

} // namespace shadelab
