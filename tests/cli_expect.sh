#!/bin/sh
# Runs a command and checks its exit code and, optionally, that its stderr (or stdout) contains a text.
#   cli_expect.sh EXIT_CODE 'TEXT OR EMPTY' COMMAND [ARGS...]
# Exactly one line on stderr is required for a non-zero exit: errors are one clear line.
expected_rc=$1; expected_text=$2; shift 2
out=$(mktemp); err=$(mktemp)
"$@" >"$out" 2>"$err"; rc=$?
status=0
if [ "$rc" != "$expected_rc" ]; then echo "exit code $rc, expected $expected_rc"; status=1; fi
if [ -n "$expected_text" ] && ! grep -qF -- "$expected_text" "$err" "$out"; then
  echo "output does not contain: $expected_text"; status=1
fi
if [ "$expected_rc" != 0 ] && [ "$(wc -l <"$err")" != 1 ]; then echo "stderr is not exactly one line"; status=1; fi
if [ $status != 0 ]; then echo "--- stdout"; cat "$out"; echo "--- stderr"; cat "$err"; fi
rm -f "$out" "$err"
exit $status
