#pragma once
// A folder of its own for the files a test writes (mkdtemp under the system's temporary folder),
// removed with everything in it at the end of the test.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace shadelab::test {

struct TempDir {
    std::filesystem::path path;
    explicit TempDir(const std::string& prefix = "shadelab") {
        std::string name = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
        if (!::mkdtemp(name.data())) ADD_FAILURE() << "mkdtemp failed";
        path = name;
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    // Writes `text` to path/file and returns its path.
    std::filesystem::path write(const std::string& file, const std::string& text) const {
        std::ofstream(path / file) << text;
        return path / file;
    }
};

} // namespace shadelab::test
