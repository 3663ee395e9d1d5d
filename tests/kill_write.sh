#!/bin/sh
# A render killed outright (kill -9) at any moment leaves its target as the old bytes or as a
# complete PNG, never a truncated one. A render over an old 16x16 PNG is killed RUNS times, at seeded
# random times:
#   - half of them across the whole run of a 4096x4096 render;
#   - half of them while the PNG is being written. The write is a few ms of a 2 s run, which kills
#     across the run seldom hit, so in these runs (1024x1024, to be quicker) hold_writes.sh holds the
#     PNG's write and each fsync for 0.25 s, and the kill comes 0 to 0.6 s after the write has begun (a
#     temporary file appeared, or the target changed): before the rename (the old bytes stay, and the
#     temporary file is left), or after it, during the folder's fsync (the new PNG is whole). A write
#     that truncated the target first, as fopen("wb") does, is caught there.
# Each time the target must hash to the old file or to the complete new one (renders are deterministic,
# so a full run's PNG is what a finished write gives), and the only thing a kill may leave is the
# temporary file beside the target (.NAME.tmp-XXXXXX).
#   kill_write.sh SHADELAB OUT_DIR [RUNS] [SEED]
set -u
shadelab=$1; out=$2; runs=${3:-20}; seed=${4:-29}
command -v strace >/dev/null 2>&1 || { echo "strace not found (apt-get install strace)"; exit 1; }
mkdir -p "$out"
root=$(mktemp -d "$out/kill-write.XXXXXX")
pid=""
cleanup() { [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$root"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
sum_of() { sha256sum "$1" | cut -d' ' -f1; }
now() { date +%s.%N; }
temp_there() { for f in "$root"/t/.keep.png.tmp-*; do [ -e "$f" ] && return 0; done; return 1; }
writing() { temp_there || ! cmp -s "$root/old.png" "$root/t/keep.png"; }
export SHADELAB_VALIDATION=0  # nothing a killed render says is read

"$shadelab" render --size 16x16 --output "$root/old.png" || fail "the old render"
"$shadelab" render --size 1024x1024 --output "$root/new-1024.png" || fail "the full 1024x1024 render"
start=$(now)
"$shadelab" render --size 4096x4096 --output "$root/new-4096.png" || fail "the full 4096x4096 render"
span=$(echo "$start $(now)" | awk '{print $2 - $1}')
old=$(sum_of "$root/old.png")
mkdir "$root/t"
old_kept=0; new_written=0; leftovers=0; in_write=0
for delay in $(awk -v seed="$seed" -v n="$runs" -v span="$span" 'BEGIN { srand(seed)
    for (i = 0; i < n; i++) printf "%s%.3f\n", i % 2 ? "w" : "", i % 2 ? rand() * 0.6 : rand() * span }'); do
  cp "$root/old.png" "$root/t/keep.png"
  case $delay in
    w*)
      delay=${delay#w}
      size=1024x1024
      "$(dirname "$0")/hold_writes.sh" "$shadelab" render --size $size --output "$root/t/keep.png" >/dev/null 2>&1 &
      tracer=$!
      sleep 0.05; pid=$(pgrep -P "$tracer")
      while ! writing && kill -0 "$tracer" 2>/dev/null; do sleep 0.01; done
      kill -0 "$tracer" 2>/dev/null && in_write=$((in_write + 1)) ;;
    *)
      size=4096x4096
      "$shadelab" render --size $size --output "$root/t/keep.png" >/dev/null 2>&1 &
      pid=$! tracer=$! ;;
  esac
  sleep "$delay"
  [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null
  wait "$tracer" 2>/dev/null
  pid=""
  got=$(sum_of "$root/t/keep.png")
  if [ "$got" = "$old" ]; then old_kept=$((old_kept + 1))
  elif [ "$got" = "$(sum_of "$root/new-${size%x*}.png")" ]; then new_written=$((new_written + 1))
  else fail "killed $delay s in: keep.png is neither the old file nor the complete new one"; fi
  for f in "$root"/t/* "$root"/t/.[!.]*; do
    [ -e "$f" ] || continue
    case "${f##*/}" in
      keep.png) ;;
      .keep.png.tmp-??????) leftovers=$((leftovers + 1)); rm -f "$f" ;;
      *) fail "killed $delay s in: an unexpected file ${f##*/}" ;;
    esac
  done
done
echo "full 4096x4096 render $span s; $runs kills, $in_write of them while the PNG was written: $old_kept left the old bytes" \
     "($leftovers with its temporary file), $new_written the complete new PNG"
# The kills during the write must have hit it: else this test could not have seen a truncated file.
[ "$in_write" -gt 0 ] || fail "no kill landed inside the write"
echo ok
