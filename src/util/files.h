// Output folders and files, as the command line names them.
#pragma once
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include "util/error.h"

namespace shadelab {

// Creates `folder` and its parents. A folder that cannot be made (a read-only place, a file of that
// name) is the user's to fix, so it is an InputError naming the folder, not a filesystem exception.
inline void make_folder(const std::filesystem::path& folder) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) throw InputError(folder.string() + ": cannot create folder (" + ec.message() + ")");
}

// Writes `size` bytes to `path` and closes it before returning, each step checked. A place that cannot
// be opened was the user's to choose: InputError("PATH: cannot write WHAT (...)"). A write or a close
// that fails (a full disk; a short text is only written by the close's flush) is the machine's:
// EnvironmentError("PATH: cannot write WHAT: REASON"), and a partial regular file is removed rather
// than left looking whole (a device such as /dev/full is left alone).
inline void write_bytes(const std::filesystem::path& path, const void* data, size_t size, const std::string& what) {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) throw InputError(path.string() + ": cannot write " + what + " (is the folder there and writable?)");
    int error = 0;
    if (std::fwrite(data, 1, size, file) != size) error = errno ? errno : EIO;
    if (std::fclose(file) != 0 && !error) error = errno ? errno : EIO;
    if (!error) return;
    std::error_code ignored;
    if (std::filesystem::is_regular_file(path, ignored)) std::filesystem::remove(path, ignored);
    throw EnvironmentError(path.string() + ": cannot write " + what + ": " + std::strerror(error));
}

// Text files: results, reports and scenes, which a chart script started next reads whole.
inline void write_file(const std::filesystem::path& path, const std::string& text) {
    write_bytes(path, text.data(), text.size(), "file");
}

} // namespace shadelab
