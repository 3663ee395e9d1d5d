#!/bin/sh
# Shader hot reload survives a broken shader. Run under xvfb_run.sh:
#   view_reload.sh SHADELAB PNG_COMPARE SHADERS_DIR OUT_DIR
# The viewer watches a private copy of shaders/. The test breaks lighting.glsl and waits for the
# error, mends it and waits for the reload, then breaks it again and ends the viewer with SIGTERM. It
# must exit 0 with no validation message, and its last picture must still equal `render`'s: the last
# good pipeline kept drawing.
set -u
shadelab=$1; compare=$2; shaders=$3; out=$4
dir=$(mktemp -d); err="$out/view-reload.stderr"
cp "$shaders"/* "$dir"/
"$shadelab" view --hide-ui --size 96x96 --frames 100000 --shaders "$dir" --screenshot "$out/view-reload.png" 2>"$err" &
vpid=$!
cleanup() { kill "$vpid" 2>/dev/null; rm -rf "$dir"; }
trap cleanup EXIT
# wait_for TEXT: until the viewer's stderr holds TEXT N times (N = $2, default 1), 45 s at most. The
# viewer polls every 0.25 s, between frames. Once, with an ASan build and three other view tests on
# the same 2 cores, the first error did not come within an earlier limit of 20 s; six busy loops beside
# it do not slow it past 6 s, so the cause is not known, and the wider limit only tells a slow machine
# from a hang.
wait_for() {
  i=0
  while [ "$(grep -c -F -- "$1" "$err")" -lt "${2:-1}" ]; do
    kill -0 "$vpid" 2>/dev/null || { echo "viewer exited early"; cat "$err"; exit 1; }
    [ $i -lt 900 ] || { echo "timed out waiting for: $1"; cat "$err"; exit 1; }
    sleep 0.05; i=$((i + 1))
  done
}
wait_for "watching"
cp "$dir/lighting.glsl" "$dir/lighting.good"
printf '\nthis is not GLSL;\n' >>"$dir/lighting.glsl"
wait_for "shader error" 1
grep -q "lighting.glsl" "$err" || { echo "the error does not name lighting.glsl"; cat "$err"; exit 1; }
cp "$dir/lighting.good" "$dir/lighting.glsl"
wait_for "shaders reloaded" 1
printf '\nvec3 broken(\n' >>"$dir/lighting.glsl"
wait_for "shader error" 2
kill -TERM "$vpid"
wait "$vpid"; rc=$?
[ $rc = 0 ] || { echo "viewer exit code $rc"; cat "$err"; exit 1; }
"$shadelab" render --size 96x96 --output "$out/view-reload-render.png" || exit 1
"$compare" "$out/view-reload-render.png" "$out/view-reload.png" --max-diff 2
