#include "util/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/error.h"
#include "util/interrupt.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

// Six letters that no other writer in this process or another picks at the same moment; O_EXCL makes
// a clash a retry, never a shared file.
std::string random_suffix() {
    static std::atomic<uint64_t> counter{0};
    uint64_t x = uint64_t(std::chrono::steady_clock::now().time_since_epoch().count()) ^ (uint64_t(::getpid()) << 32) ^
                 (counter.fetch_add(1) * 0x9E3779B97F4A7C15ull);
    static const char letters[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    std::string out;
    for (int i = 0; i < 6; ++i) {
        x ^= x >> 33, x *= 0xff51afd7ed558ccdull, x ^= x >> 33;
        out += letters[x % 62];
    }
    return out;
}

bool place_error(int error) {
    return error == ENOENT || error == ENOTDIR || error == EACCES || error == EPERM || error == EROFS || error == ENAMETOOLONG ||
           error == ELOOP || error == EISDIR;
}

[[noreturn]] void fail_to_open(const fs::path& path, const std::string& what, int error) {
    if (error == EISDIR) throw InputError(path.string() + ": cannot write " + what + " (it is a folder)");
    if (place_error(error)) throw InputError(path.string() + ": cannot write " + what + " (is the folder there and writable?)");
    throw EnvironmentError(path.string() + ": cannot write " + what + ": " + std::strerror(error));
}

// Writes all of it, restarting after a signal; returns 0 or the errno of the failure.
int write_all(int fd, const void* data, size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t n = ::write(fd, p, std::min<size_t>(size, size_t(1) << 30));
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        if (n == 0) return EIO;
        p += n;
        size -= size_t(n);
    }
    return 0;
}

// A device or a pipe cannot be replaced by a rename: it is written where it is.
void write_in_place(const fs::path& shown, const fs::path& target, const void* data, size_t size, const std::string& what) {
    const int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) fail_to_open(shown, what, errno);
    int error = write_all(fd, data, size);
    if (::close(fd) != 0 && !error) error = errno;
    if (error) throw EnvironmentError(shown.string() + ": cannot write " + what + ": " + std::strerror(error));
}

} // namespace

// The link is kept and its target replaced, as writing through the link with fopen would have changed
// the target. A link into another folder is followed there, so the temporary file sits beside the file
// it replaces, on its file system.
fs::path follow_symlinks(const fs::path& path) {
    fs::path p = path;
    for (int hops = 0; hops < 40; ++hops) {
        struct stat st {};
        if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
        std::error_code ec;
        const fs::path link = fs::read_symlink(p, ec);
        if (ec) return p;
        p = link.is_absolute() ? link : p.parent_path() / link;
    }
    throw InputError(path.string() + ": too many levels of symbolic links");
}

std::string temp_prefix(const fs::path& target) {
    // Cut so that the temporary name stays within NAME_MAX (255) however long the target's name is.
    return "." + target.filename().string().substr(0, 200) + ".tmp-";
}

void replace_file(const fs::path& path, const void* data, size_t size, const std::string& what) {
    const fs::path target = follow_symlinks(path);
    struct stat old {};
    const bool exists = ::stat(target.c_str(), &old) == 0;
    if (exists && S_ISDIR(old.st_mode)) fail_to_open(path, what, EISDIR);
    if (exists && !S_ISREG(old.st_mode)) return write_in_place(path, target, data, size, what);

    const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    fs::path temp;
    int fd = -1, slot = -1;
    for (int attempt = 0; fd < 0; ++attempt) {
        temp = folder / (temp_prefix(target) + random_suffix());
        slot = hold_temp_file(temp.c_str());  // so that Ctrl-C, from here on, removes it
        // A new file gets what fopen would give it, 0666 less the umask; a replacement, the old mode (below).
        fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, exists ? 0600 : 0666);
        if (fd >= 0) break;
        const int error = errno;
        release_temp_file(slot);
        if (error != EEXIST || attempt >= 100) fail_to_open(path, what, error);
    }
    int error = 0;
    if (exists) {
        // The owner first: a change of owner clears the set-user-ID and set-group-ID bits fchmod restores.
        // Only a privileged process can give a file to another user: where it may not, the new file is
        // the writer's, as a file it created is.
        if ((old.st_uid != ::geteuid() || old.st_gid != ::getegid()) && ::fchown(fd, old.st_uid, old.st_gid) != 0) {
        }
        if (::fchmod(fd, old.st_mode & 07777) != 0) error = errno;
    }
    if (!error) error = write_all(fd, data, size);
    if (!error && ::fsync(fd) != 0) error = errno;
    if (::close(fd) != 0 && !error) error = errno;
    if (!error && ::rename(temp.c_str(), target.c_str()) != 0) error = errno;
    if (error) {
        ::unlink(temp.c_str());
        release_temp_file(slot);
        throw EnvironmentError(path.string() + ": cannot write " + what + ": " + std::strerror(error));
    }
    release_temp_file(slot);
    // The rename is durable once the folder is: after a crash the name holds the new file, not nothing.
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        const int synced = ::fsync(dir) == 0 ? 0 : errno;
        ::close(dir);
        if (synced && synced != EINVAL)  // EINVAL: a file system that cannot sync a folder
            throw EnvironmentError(path.string() + ": written, but its folder could not be synced: " + std::strerror(synced));
    }
}

} // namespace shadelab
