// Files replaced whole or not at all (util/atomic_file.h), and output folders replaced whole
// (util/output_folder.h): modes, symlinks, devices and pipes, failures that must keep the old bytes.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <csignal>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "temp_dir.h"

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/files.h"
#include "util/output_folder.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void put(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

mode_t mode_of(const fs::path& p) {
    struct stat st {};
    ::stat(p.c_str(), &st);
    return st.st_mode & 07777;
}

// Every entry of `dir`, by name: what a write leaves behind.
std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

TEST(AtomicFile, ReplacesTheBytesAndKeepsTheMode) {
    TempDir d;
    const fs::path f = d.path / "keep.txt";
    put(f, "old bytes, longer than the new ones");
    ::chmod(f.c_str(), 0640);
    write_file(f, "new");
    EXPECT_EQ(read(f), "new");
    EXPECT_EQ(mode_of(f), 0640u);
    EXPECT_EQ(entries(d.path), std::vector<std::string>{"keep.txt"});  // no temporary file left
}

TEST(AtomicFile, ANewFileGetsTheUmasksMode) {
    TempDir d;
    const mode_t mask = ::umask(027);
    write_file(d.path / "new.txt", "x");
    ::umask(mask);
    EXPECT_EQ(mode_of(d.path / "new.txt"), 0640u);  // 0666 less 027, as fopen gives it
}

TEST(AtomicFile, ASymlinksTargetIsReplacedAndTheLinkKept) {
    TempDir d;
    fs::create_directory(d.path / "real");
    put(d.path / "real" / "scene.json", "old");
    ::chmod((d.path / "real" / "scene.json").c_str(), 0600);
    fs::create_symlink("real/scene.json", d.path / "link.json");  // relative, into another folder
    fs::create_symlink("link.json", d.path / "link2.json");       // a link to the link
    write_file(d.path / "link2.json", "new");
    EXPECT_TRUE(fs::is_symlink(d.path / "link.json"));
    EXPECT_TRUE(fs::is_symlink(d.path / "link2.json"));
    EXPECT_EQ(read(d.path / "real" / "scene.json"), "new");
    EXPECT_EQ(mode_of(d.path / "real" / "scene.json"), 0600u);
    EXPECT_EQ(entries(d.path / "real"), std::vector<std::string>{"scene.json"});  // the temp was beside the target
}

TEST(AtomicFile, ADanglingSymlinkGetsItsTargetMade) {
    TempDir d;
    fs::create_symlink("made.txt", d.path / "link.txt");
    write_file(d.path / "link.txt", "made");
    EXPECT_TRUE(fs::is_symlink(d.path / "link.txt"));
    EXPECT_EQ(read(d.path / "made.txt"), "made");
}

TEST(AtomicFile, AFolderOrAMissingFolderIsTheUsersToFix) {
    TempDir d;
    fs::create_directory(d.path / "dir");
    EXPECT_THROW(write_file(d.path / "dir", "x"), InputError);
    try {
        write_file(d.path / "no-such" / "x.png", "x");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no-such/x.png: cannot write file"), std::string::npos) << e.what();
    }
    EXPECT_EQ(entries(d.path), std::vector<std::string>{"dir"});
}

// A write that fails part way (RLIMIT_FSIZE: EFBIG past the limit, as a full disk fails) keeps the old
// file byte for byte and leaves no temporary file. In a child, so the limit binds no one else.
TEST(AtomicFile, AFailedWriteKeepsTheOldBytes) {
    TempDir d;
    const fs::path f = d.path / "keep.png";
    const std::string old(300, 'o');
    put(f, old);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{1000, 1000};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        try {
            write_bytes(f, std::string(5000, 'n').data(), 5000, "PNG");
        } catch (const EnvironmentError& e) {
            const std::string m = e.what();
            ::_exit(m.find("keep.png: cannot write PNG: File too large") != std::string::npos ? 0 : 2);
        } catch (...) {
            ::_exit(3);
        }
        ::_exit(4);  // no error at all
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "2: wrong message, 3: wrong error, 4: no error";
    EXPECT_EQ(read(f), old);
    EXPECT_EQ(entries(d.path), std::vector<std::string>{"keep.png"});
}

// A pipe (or a device) cannot be renamed over: it is written where it is, and stays a pipe. The test
// holds the pipe open for reading and writing, so that neither end's open waits for the other.
TEST(AtomicFile, APipeIsWrittenInPlace) {
    TempDir d;
    const fs::path fifo = d.path / "pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const int held = ::open(fifo.c_str(), O_RDWR | O_NONBLOCK);
    ASSERT_GE(held, 0);
    write_file(fifo, "through the pipe");
    char got[64] = {};
    const ssize_t n = ::read(held, got, sizeof got);
    ::close(held);
    EXPECT_EQ(std::string(got, size_t(std::max<ssize_t>(n, 0))), "through the pipe");
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_EQ(entries(d.path), std::vector<std::string>{"pipe"});
}

const std::vector<std::string> kOwned = {"results.json", "images"};

TEST(OutputFolder, ARunReplacesTheWholeFolder) {
    TempDir d;
    const fs::path out = d.path / "out";
    fs::create_directories(out / "images");
    put(out / "results.json", "old run");
    put(out / "images" / "old.png", "old image");
    put(out / ".results.json.tmp-AbC123", "a leftover of a killed write");
    ::chmod(out.c_str(), 0750);
    OutputFolder f = stage_folder(out.string(), kOwned);
    EXPECT_EQ(f.stage.parent_path(), out.parent_path());  // beside it, on the same file system
    EXPECT_EQ(read(out / "results.json"), "old run");       // untouched until the commit
    fs::create_directory(f.stage / "images");
    put(f.stage / "results.json", "new run");
    put(f.stage / "images" / "new.png", "new image");
    commit_folder(f, kOwned);
    EXPECT_EQ(read(out / "results.json"), "new run");
    EXPECT_EQ(entries(out), (std::vector<std::string>{"images", "results.json"}));
    EXPECT_EQ(entries(out / "images"), std::vector<std::string>{"new.png"});
    EXPECT_EQ(mode_of(out), 0750u);
    EXPECT_EQ(entries(d.path), std::vector<std::string>{"out"});  // the old run is gone, no stage left
}

TEST(OutputFolder, ANewFolderIsMadeWhole) {
    TempDir d;
    const fs::path out = d.path / "a" / "b";
    OutputFolder f = stage_folder(out.string() + "/", kOwned);
    put(f.stage / "results.json", "new run");
    EXPECT_FALSE(fs::exists(out));
    commit_folder(f, kOwned);
    EXPECT_EQ(read(out / "results.json"), "new run");
    EXPECT_EQ(entries(d.path / "a"), std::vector<std::string>{"b"});
}

TEST(OutputFolder, AFailedRunLeavesTheOldOneAsItWas) {
    TempDir d;
    const fs::path out = d.path / "out";
    fs::create_directory(out);
    put(out / "results.json", "old run");
    EXPECT_THROW(run_in_output_folder(out.string(), kOwned, [](const fs::path& stage) -> int {
                     put(stage / "results.json", "half a run");
                     throw EnvironmentError((stage / "images" / "x.png").string() + ": cannot write PNG: No space left on device");
                 }),
                 EnvironmentError);
    EXPECT_EQ(read(out / "results.json"), "old run");
    EXPECT_EQ(entries(d.path), std::vector<std::string>{"out"});
    // The message names the file where the user will look for it, not in the staging folder.
    try {
        run_in_output_folder(out.string(), kOwned, [](const fs::path& stage) -> int {
            throw EnvironmentError((stage / "images" / "x.png").string() + ": cannot write PNG");
        });
    } catch (const EnvironmentError& e) {
        EXPECT_EQ(std::string(e.what()), (out / "images" / "x.png").string() + ": cannot write PNG");
    }
}

TEST(OutputFolder, AFolderWithAUsersFileIsRefused) {
    TempDir d;
    const fs::path out = d.path / "out";
    fs::create_directory(out);
    put(out / "results.json", "old run");
    put(out / "notes.txt", "mine");
    try {
        stage_folder(out.string(), kOwned);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("out: holds notes.txt, which this command does not write"), std::string::npos) << e.what();
    }
    EXPECT_EQ(entries(d.path), std::vector<std::string>{"out"});
}

TEST(OutputFolder, TheWorkingFolderIsRefused) {
    TempDir d;
    const fs::path before = fs::current_path();
    fs::create_directory(d.path / "inner");
    fs::current_path(d.path / "inner");
    EXPECT_THROW(stage_folder(".", kOwned), InputError);
    EXPECT_THROW(stage_folder("..", kOwned), InputError);
    EXPECT_THROW(stage_folder("/", kOwned), InputError);
    fs::current_path(before);
    EXPECT_EQ(entries(d.path), std::vector<std::string>{"inner"});
}

} // namespace
} // namespace shadelab
