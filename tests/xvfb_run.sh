#!/bin/sh
# Runs a command under a private Xvfb server and returns its exit code:  xvfb_run.sh COMMAND [ARGS...]
# Xvfb picks a free display number itself (-displayfd: it tries each number until one is free and
# writes it back), so parallel tests never race for one. The server is stopped by its own PID.
command -v Xvfb >/dev/null 2>&1 || { echo "Xvfb not found (apt-get install xvfb)"; exit 1; }
fdfile=$(mktemp)
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp 3>"$fdfile" >/dev/null 2>&1 &
xpid=$!
cleanup() { kill "$xpid" 2>/dev/null; wait "$xpid" 2>/dev/null; rm -f "$fdfile"; }
trap cleanup EXIT
i=0
while [ ! -s "$fdfile" ] && [ $i -lt 200 ]; do
  kill -0 "$xpid" 2>/dev/null || { echo "Xvfb exited before it was ready"; exit 1; }
  sleep 0.05; i=$((i + 1))
done
display=$(head -n 1 "$fdfile")
[ -n "$display" ] || { echo "Xvfb did not report a display within 10 s"; exit 1; }
DISPLAY=":$display" "$@"
