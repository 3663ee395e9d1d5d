// Files replaced whole or not at all: every file shadelab writes goes through replace_file.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>

namespace shadelab {

// Replaces the file at `path` with `size` bytes, atomically: the bytes go to a temporary file in the
// same folder (".NAME.tmp-XXXXXX"), which is flushed and fsynced, renamed over NAME, and then the
// folder is fsynced. A reader, or a crash, sees the old file or the new one, never a mix or a
// truncated file. On any failure the old file is left byte for byte as it was and the temporary
// file is removed; only a process killed outright (kill -9, a power cut) can leave one behind.
//   - The new file keeps the old one's permission bits (and its owner, where the process may set it);
//     a new file gets 0666 less the umask, as fopen would give it.
//   - A symlink is followed: the file it names (through every link) is replaced and the link is kept.
//   - A target that exists and is not a regular file (a device such as /dev/null, a pipe) cannot be
//     replaced, and is written in place.
//   - A file with other hard links is replaced by a new file; its other names keep the old bytes.
// Errors name `path` and say what was being written (`what`: "PNG", "file"): InputError where the
// place cannot be written at all (no such folder, no permission, a folder of that name), which is the
// user's to fix; EnvironmentError where a write, sync, close or rename fails (a full disk).
void replace_file(const std::filesystem::path& path, const void* data, size_t size, const std::string& what);

// `path` with every symlink at its end followed: the file or folder it finally names, which need not
// exist. Throws InputError for a loop of links.
std::filesystem::path follow_symlinks(const std::filesystem::path& path);

// The name a temporary file for `target` takes before it is renamed, without its random suffix:
// ".NAME.tmp-". Tests and the documentation of leftovers use it.
std::string temp_prefix(const std::filesystem::path& target);

} // namespace shadelab
