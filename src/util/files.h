// Output folders and files, as the command line names them.
#pragma once
#include <filesystem>
#include <string>
#include <system_error>

#include "util/atomic_file.h"
#include "util/error.h"

namespace shadelab {

// Creates `folder` and its parents. A folder that cannot be made (a read-only place, a file of that
// name) is the user's to fix, so it is an InputError naming the folder, not a filesystem exception.
inline void make_folder(const std::filesystem::path& folder) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) throw InputError(folder.string() + ": cannot create folder (" + ec.message() + ")");
}

// Writes `size` bytes to `path`, replacing it whole or not at all (replace_file in util/atomic_file.h:
// a temporary file beside it, synced and renamed over it; a symlink's target is replaced and the link
// kept; the mode kept). A place that cannot be written was the user's to choose:
// InputError("PATH: cannot write WHAT (...)"). A write, sync, close or rename that fails (a full disk)
// is the machine's: EnvironmentError("PATH: cannot write WHAT: REASON"), and the old file is as it was.
inline void write_bytes(const std::filesystem::path& path, const void* data, size_t size, const std::string& what) {
    replace_file(path, data, size, what);
}

// Text files: results, reports and scenes, which a chart script started next reads whole.
inline void write_file(const std::filesystem::path& path, const std::string& text) {
    write_bytes(path, text.data(), text.size(), "file");
}

} // namespace shadelab
