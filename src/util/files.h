// Output folders and files, as the command line names them.
#pragma once
#include <filesystem>
#include <fstream>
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

// Writes `text` to `path` and closes it before returning, so that a chart script started next reads
// the whole file (an open stream still holds a short text in its buffer) and a failed flush is seen.
// The place was the user's to choose, as a PNG's is: InputError("PATH: cannot write file").
inline void write_file(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw InputError(path.string() + ": cannot write file");
}

} // namespace shadelab
