#!/bin/sh
# Shader hot reload survives a broken shader. Run under xvfb_run.sh:
#   view_reload.sh SHADELAB PNG_COMPARE SHADERS_DIR OUT_DIR
# The viewer watches a private copy of shaders/. The test breaks lighting.glsl and waits for the
# error, mends it and waits for the reload, then breaks it again; then it gives lighting.glsl a #define
# that doubles at each level (2^40 terms), which must be stopped by the run-time compiler's bound
# (SHADELAB_GLSL_LIMITS, lowered here so that it takes seconds) and reported as too large; and it ends
# the viewer with SIGTERM. It must exit 0 with no validation message, and its last picture must still
# equal `render`'s: the last good pipeline kept drawing.
set -u
shadelab=$1; compare=$2; shaders=$3; out=$4
# The watched folder holds the shaders alone: any other file written there would be a change too. The
# good copy and the mend's new file sit beside it, on the same file system, so the mend is one rename.
root=$(mktemp -d); dir="$root/shaders"; err="$out/view-reload.stderr"
mkdir "$dir" && cp "$shaders"/* "$dir"/
: >"$err"  # before the viewer starts: wait_for must never grep a file that is not there yet (below)
SHADELAB_GLSL_LIMITS=160,30 "$shadelab" view --hide-ui --size 96x96 --frames 100000 --shaders "$dir" --screenshot "$out/view-reload.png" 2>"$err" &
vpid=$!
cleanup() { kill "$vpid" 2>/dev/null; rm -rf "$root"; }
trap cleanup EXIT
# wait_for TEXT: until the viewer's stderr holds TEXT N times (N = $2, default 1), 45 s at most (the
# viewer polls every 0.25 s, between frames; the limit only tells a slow machine from a hang). A count
# that cannot be read is 0. This test used to fail now and then with four view tests on 2 cores: the
# viewer's stderr did not exist yet when the first grep ran, `[ "" -lt 1 ]` failed, the loop ended as
# if "watching" had been seen, and the shader was broken before the viewer took its first look at the
# folder, so it never saw a change.
wait_for() {
  i=0
  while :; do
    n=$(grep -c -F -- "$1" "$err" 2>/dev/null)
    [ "${n:-0}" -ge "${2:-1}" ] && return 0
    kill -0 "$vpid" 2>/dev/null || { echo "viewer exited early"; cat "$err"; exit 1; }
    [ $i -lt 900 ] || { echo "timed out waiting for: $1"; cat "$err"; exit 1; }
    sleep 0.05; i=$((i + 1))
  done
}
wait_for "watching"
cp "$dir/lighting.glsl" "$root/lighting.good"
printf '\nthis is not GLSL;\n' >>"$dir/lighting.glsl"
wait_for "shader error" 1
grep -q "lighting.glsl" "$err" || { echo "the error does not name lighting.glsl"; cat "$err"; exit 1; }
# Mended by a rename, in one step: a copy over the file could be read half written, an error that
# would count as the second one below before the second break was made.
cp "$root/lighting.good" "$root/lighting.new" && mv "$root/lighting.new" "$dir/lighting.glsl"
wait_for "shaders reloaded" 1
printf '\nvec3 broken(\n' >>"$dir/lighting.glsl"
wait_for "shader error" 2
cp "$root/lighting.good" "$root/lighting.bomb"
{ echo '#define SHADELAB_B0 (1.0)'
  i=1; while [ $i -le 40 ]; do echo "#define SHADELAB_B$i (SHADELAB_B$((i - 1)) + SHADELAB_B$((i - 1)))"; i=$((i + 1)); done
  echo 'float shadelab_bomb() { return SHADELAB_B40; }'; } >>"$root/lighting.bomb"
mv "$root/lighting.bomb" "$dir/lighting.glsl"
wait_for "shader error" 3
grep -q "phong.frag: shader too large to compile (more than 160 MiB of memory" "$err" || { echo "not reported as too large"; cat "$err"; exit 1; }
kill -TERM "$vpid"
wait "$vpid"; rc=$?
[ $rc = 0 ] || { echo "viewer exit code $rc"; cat "$err"; exit 1; }
"$shadelab" render --size 96x96 --output "$out/view-reload-render.png" || exit 1
"$compare" "$out/view-reload-render.png" "$out/view-reload.png" --max-diff 2
