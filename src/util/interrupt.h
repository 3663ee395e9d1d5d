// Ctrl-C (SIGINT) and SIGTERM: what a command does when asked to stop.
#pragma once

namespace shadelab {

// The default for every command (main sets it): the signal removes the temporary files of the writes
// in flight (replace_file's, util/atomic_file.h) and ends the process at once with 128 + the signal's
// number (130 for SIGINT, 143 for SIGTERM), so an interrupted write leaves neither a partial output
// nor a temporary file.
void exit_on_interrupt();

// For runs made of steps (compare's configurations, bench's scenes): the first signal is only noted,
// so that the run can stop at its next step and write what it has done; a second one ends the process
// as exit_on_interrupt does.
void stop_on_interrupt();

// The signal noted since stop_on_interrupt (SIGINT or SIGTERM), or 0 if none came.
int interrupt_signal();

// The exit code of a run stopped by `signal`, as a shell reports a process the signal ended: 128 + it.
int interrupted_exit_code(int signal);

// What replace_file calls around a temporary file, so that the handler can remove it: hold_temp_file
// copies `path` (it returns -1 where every slot is taken or the path is too long; such a file is left
// if a signal ends the process) and release_temp_file forgets it once it is renamed or removed.
int hold_temp_file(const char* path);
void release_temp_file(int slot);

} // namespace shadelab
