#!/bin/sh
# The viewer closes cleanly on SIGINT (Ctrl-C) and on SIGTERM, as closing the window does: exit 0, no
# validation message, its --screenshot and --save-at-exit written whole (the screenshot equal to
# `render`'s picture), and no temporary file. Run under xvfb_run.sh:
#   view_signal.sh SHADELAB PNG_COMPARE OUT_DIR
set -u
shadelab=$1; compare=$2; out=$3
mkdir -p "$out"
root=$(mktemp -d "$out/view-signal.XXXXXX")
vpid=""
cleanup() { [ -n "$vpid" ] && kill -9 "$vpid" 2>/dev/null; rm -rf "$root"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$shadelab" render --size 96x96 --output "$root/render.png" || fail "render"
for sig in INT TERM; do
  err="$root/view-$sig.stderr"
  : >"$err"
  # SIGINT at its default, as a terminal's Ctrl-C finds it (a background job would start with it ignored).
  env --default-signal=INT "$shadelab" view --hide-ui --size 96x96 --frames 100000 --screenshot "$root/view-$sig.png" \
      --save "$root/saved-$sig.json" --save-at-exit 2>"$err" &
  vpid=$!
  # "watching" is printed once the window is open and the signal handlers are in place.
  i=0
  until grep -q "watching" "$err"; do
    kill -0 "$vpid" 2>/dev/null || { cat "$err"; fail "SIG$sig: the viewer ended early"; }
    [ $i -lt 900 ] || { cat "$err"; fail "SIG$sig: the viewer did not start"; }
    sleep 0.05; i=$((i + 1))
  done
  sleep 0.3
  kill -$sig "$vpid"
  wait "$vpid"; rc=$?; vpid=""
  [ $rc = 0 ] || { cat "$err"; fail "SIG$sig: exit code $rc"; }
  "$compare" "$root/render.png" "$root/view-$sig.png" --max-diff 2 || fail "SIG$sig: the screenshot is not render's picture"
  "$shadelab" render "$root/saved-$sig.json" --size 96x96 --output "$root/saved-$sig.png" || fail "SIG$sig: the saved scene"
  "$compare" "$root/render.png" "$root/saved-$sig.png" --max-diff 0 || fail "SIG$sig: the saved scene draws another picture"
  if ls -A "$root" | grep -q '\.tmp-'; then ls -A "$root"; fail "SIG$sig: a temporary file left"; fi
done
echo ok
