// Output folders, as the command line names them.
#pragma once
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

} // namespace shadelab
