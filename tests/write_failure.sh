#!/bin/sh
# A write that fails (past a file-size limit, or on a full tmpfs) keeps the old file byte for byte,
# exits 1 with one line that names the file, and leaves no temporary file: for render, the viewer's
# save, compare (its folder, and the chart script's files) and bench.
#   write_failure.sh SHADELAB XVFB_RUN SCENE OUT_DIR
# `prlimit --fsize=N` makes a write past N bytes fail with EFBIG and needs no privilege (shadelab
# ignores the SIGXFSZ that comes with it). The tmpfs, a real ENOSPC, needs root: without it that part
# says so and is skipped.
set -u
shadelab=$1; xvfb=$2; scene=$3; out=$4
mkdir -p "$out"
root=$(mktemp -d "$out/write-failure.XXXXXX")
mnt=""
cleanup() { [ -n "$mnt" ] && umount "$mnt" 2>/dev/null; rm -rf "$root"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
sum_of() { sha256sum "$1" | cut -d' ' -f1; }
# Every file of a folder, by name and bytes.
tree_of() { (cd "$1" && find . -type f | sort | xargs sha256sum) | sha256sum | cut -d' ' -f1; }
# limited BYTES COMMAND...: runs COMMAND under the limit, its stderr into $root/log and its exit code
# into $rc. The log is written by `cat`, outside the limit, which would cut the message short.
limited() {
  bytes=$1; shift
  ( prlimit --fsize="$bytes" "$@" 2>&1 >/dev/null; echo $? >"$root/rc" ) | cat >"$root/log"
  rc=$(cat "$root/rc")
}
# check_failure LOG RC TEXT: exit code 1, one line on stderr, and TEXT in it.
check_failure() {
  [ "$2" = 1 ] || { cat "$1"; fail "exit code $2, expected 1"; }
  [ "$(wc -l <"$1")" = 1 ] || { cat "$1"; fail "not one line"; }
  grep -qF -- "$3" "$1" || { cat "$1"; fail "the message does not name $3"; }
}
# No temporary file (.NAME.tmp-*) or staging folder (.NAME.new-*, .NAME.old-*) left in a folder.
no_leftovers() {
  if ls -A "$1" | grep -q -e '\.tmp-' -e '\.new-' -e '\.old-'; then ls -A "$1"; fail "leftovers in $1"; fi
}

# render: the old PNG stays.
"$shadelab" render --size 64x64 --output "$root/keep.png" || fail "first render"
old=$(sum_of "$root/keep.png")
limited 2000 "$shadelab" render --size 256x256 --output "$root/keep.png"
check_failure "$root/log" $rc "$root/keep.png: cannot write PNG: File too large"
[ "$(sum_of "$root/keep.png")" = "$old" ] || fail "render: keep.png changed"
no_leftovers "$root"

# The same on a full disk: the default scene to keep.png on a 120 KB tmpfs, then 1024x1024 over it.
mkdir "$root/tmpfs"
if mount -t tmpfs -o size=120k tmpfs "$root/tmpfs" 2>/dev/null; then
  mnt="$root/tmpfs"
  "$shadelab" render --output "$mnt/keep.png" || fail "render onto the tmpfs"
  old=$(sum_of "$mnt/keep.png")
  "$shadelab" render --size 1024x1024 --output "$mnt/keep.png" >"$root/log" 2>&1
  check_failure "$root/log" $? "$mnt/keep.png: cannot write PNG: No space left on device"
  [ "$(sum_of "$mnt/keep.png")" = "$old" ] || fail "tmpfs: keep.png changed"
  no_leftovers "$mnt"
  umount "$mnt" && mnt=""
else
  echo "tmpfs part skipped: cannot mount one here (needs root); the file-size limit stands for a full disk"
fi

# The viewer's save, over the very scene it opened (--save may name it).
cp "$scene" "$root/mine.json"
old=$(sum_of "$root/mine.json")
( "$xvfb" prlimit --fsize=64 "$shadelab" view "$root/mine.json" --frames 2 --hide-ui --size 64x64 --save "$root/mine.json" \
    --save-at-exit 2>&1 >/dev/null; echo $? >"$root/rc" ) | grep -v "for shader changes" >"$root/log"
check_failure "$root/log" "$(cat "$root/rc")" "$root/mine.json: cannot write file: File too large"
[ "$(sum_of "$root/mine.json")" = "$old" ] || fail "view: the saved scene changed"
no_leftovers "$root"

# compare: a re-run that fails leaves the earlier run's folder as it was, with nothing beside it.
sweep="$scene --shading phong --tessellations 8 --size 32x32 --frames 1 --sweep-light 0 --quiet"
"$shadelab" compare $sweep --out "$root/cmp" >/dev/null 2>&1 || fail "first compare"
before=$(tree_of "$root/cmp")
limited 300 "$shadelab" compare $sweep --out "$root/cmp"
check_failure "$root/log" $rc "$root/cmp/images/"
grep -qF "cannot write PNG: File too large" "$root/log" || { cat "$root/log"; fail "compare: not the PNG's message"; }
[ "$(tree_of "$root/cmp")" = "$before" ] || fail "compare: the folder changed"
no_leftovers "$root"
# The chart script's files: the images and results fit under the limit, its charts do not.
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  limited 20000 "$shadelab" compare $sweep --out "$root/cmp"
  [ "$rc" = 1 ] || { cat "$root/log"; fail "compare with failing charts: exit code $rc"; }
  grep -q "charts.py: .*\.\(png\|svg\|html\): cannot write: File too large" "$root/log" || { cat "$root/log"; fail "no line naming the chart"; }
  grep -qF "shadelab: $root/cmp: " "$root/log" || { cat "$root/log"; fail "no line naming the folder"; }
  [ "$(tree_of "$root/cmp")" = "$before" ] || fail "compare: the folder changed when its charts failed"
  no_leftovers "$root"
fi

# A run that succeeds replaces the folder whole: the earlier run's phong images do not stay beside
# the new run's gouraud ones.
"$shadelab" compare $(echo "$sweep" | sed 's/--shading phong/--shading gouraud/') --out "$root/cmp" >/dev/null 2>&1 || fail "compare re-run"
ls "$root/cmp/images" | grep -q -- "-gouraud-t8.png" || fail "compare re-run: no gouraud image"
ls "$root/cmp/images" | grep -q -- "-phong-t8" && fail "compare re-run: the earlier run's images are mixed in"
no_leftovers "$root"

# bench, likewise.
bench="--frames 1 --warmup 0 --groups floor --shading phong --no-charts"
"$shadelab" bench $bench --out "$root/bench" >/dev/null 2>&1 || fail "first bench"
before=$(tree_of "$root/bench")
limited 100 "$shadelab" bench $bench --out "$root/bench"
# Its progress lines come first on stderr; the error is the last line.
tail -n 1 "$root/log" >"$root/last"
check_failure "$root/last" $rc "$root/bench/table.txt: cannot write file: File too large"
[ "$(tree_of "$root/bench")" = "$before" ] || fail "bench: the folder changed"
no_leftovers "$root"
echo ok
