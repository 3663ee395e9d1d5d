#!/bin/sh
# hold_writes.sh COMMAND [ARG...]: runs COMMAND under strace, which holds each fsync, and the first
# write of each thread, for 0.25 s: a kill or a signal sent once a render's temporary file appears then
# lands inside its write. The PNG is the first write of the thread that writes it. Later writes are not
# held: under UndefinedBehaviorSanitizer each dynamic-type check writes 16 bytes to a pipe, dozens of
# them before the PNG, and holding each would add some 17 s to every run; --seccomp-bpf stops the
# process at these two calls alone. strace takes this script's process, and COMMAND is its child.
exec strace -f --seccomp-bpf -o /dev/null -e trace=write,fsync -e inject=write:delay_enter=250000:when=1 \
  -e inject=fsync:delay_enter=250000 "$@"
