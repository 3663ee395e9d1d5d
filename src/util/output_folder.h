// The output folder of a run (compare's, bench's), replaced whole: never a mix of two runs.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "util/error.h"

namespace shadelab {

// The run writes into `stage`, a new folder beside `target` (".NAME.new-XXXXXX", on the same file
// system), and commit_folder puts it in the target's place.
struct OutputFolder {
    std::filesystem::path target;  // the folder named, with any symlinks at its end followed
    std::filesystem::path stage;   // where the run writes
    std::string shown;             // the folder as it was named, for messages
    bool committed = false;
};

// Makes the staging folder for `folder`. `folder` may be new, empty, or hold only what a run writes:
// the names in `owned` (files and folders of a run), and replace_file's leftover temporary files.
// Anything else is a user's file that replacing the folder would delete, and is refused, as is the
// working folder or one above it: InputError naming the folder.
OutputFolder stage_folder(const std::string& folder, const std::vector<std::string>& owned);

// Puts the staged run in the target's place and removes the old run. Where the file system can
// exchange two names in one step (renameat2's RENAME_EXCHANGE: ext4, XFS, Btrfs, tmpfs) the target
// names the old complete run until the instant it names the new one; elsewhere it is briefly absent
// between two renames. The folder is checked again first, as stage_folder checks it.
void commit_folder(OutputFolder& folder, const std::vector<std::string>& owned);

// Removes the staging folder of a run that failed (a no-op once committed): the target is as it was.
void discard_folder(OutputFolder& folder) noexcept;

// `message` with the staging folder's path replaced by the folder's name as given: what the user
// sees names the file in the folder they named.
std::string shown_message(const OutputFolder& folder, std::string message);

// Runs `run(stage)` in a staged folder and commits it when `run` returns, whatever its exit code (an
// interrupted run commits what it has done, marked incomplete); on an exception the stage is removed
// and the error's message names the target's files.
template <class Run>
int run_in_output_folder(const std::string& folder, const std::vector<std::string>& owned, Run run) {
    OutputFolder f = stage_folder(folder, owned);
    try {
        const int code = run(f.stage);
        commit_folder(f, owned);
        return code;
    } catch (const InputError& e) {
        const std::string message = shown_message(f, e.what());
        discard_folder(f);
        throw InputError(message);
    } catch (const EnvironmentError& e) {
        const std::string message = shown_message(f, e.what());
        discard_folder(f);
        throw EnvironmentError(message);
    } catch (...) {
        discard_folder(f);
        throw;
    }
}

} // namespace shadelab
