#!/bin/sh
# Ctrl-C (SIGINT) and SIGTERM: compare and bench stop at the next configuration, write what is done
# marked "complete": false, say how far they got, and exit 130 or 143; --merge refuses such a shard;
# render, interrupted at any moment (its write included), leaves neither a temporary file nor a
# partial PNG.
#   interrupt.sh SHADELAB SCENE OUT_DIR
set -u
shadelab_arg=$1; scene=$2; out=$3
# A background job of a shell without job control starts with SIGINT ignored; a terminal's Ctrl-C
# finds it at its default. So each run starts with it at its default: a render that ignored the
# signal would pass the render checks below without handling it.
# (env execs it: $! is shadelab's own process.)
shadelab="env --default-signal=INT $shadelab_arg"
mkdir -p "$out"
root=$(mktemp -d "$out/interrupt.XXXXXX")
pid=""
cleanup() { [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$root"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
# wait_for FILE TEXT: until FILE holds TEXT, 60 s at most, while $pid runs.
wait_for() {
  i=0
  until grep -q -- "$2" "$1" 2>/dev/null; do
    kill -0 "$pid" 2>/dev/null || { cat "$1"; fail "ended before '$2'"; }
    [ $i -lt 1200 ] || { cat "$1"; fail "timed out waiting for '$2'"; }
    sleep 0.05; i=$((i + 1))
  done
}
# wait_done DIR N: until the run staged beside DIR has written the heat maps of N configurations
# (each configuration's last image), 60 s at most, while $pid runs. compare's progress into a file
# is a line a scene, so the staged images say how far it is.
staged() { ls "$(dirname "$1")"/."$(basename "$1")".new-*/images 2>/dev/null | grep -c -- '-heat\.png$'; }
wait_done() {
  i=0
  until [ "$(staged "$1")" -ge "$2" ]; do
    kill -0 "$pid" 2>/dev/null || fail "ended before $2 configurations were done"
    [ $i -lt 1200 ] || fail "timed out waiting for $2 configurations"
    sleep 0.05; i=$((i + 1))
  done
}
json() { /usr/bin/python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print($2)" "$1"; }
no_leftovers() {
  if ls -A "$1" | grep -q -e '\.tmp-' -e '\.new-' -e '\.old-'; then ls -A "$1"; fail "leftovers in $1"; fi
}

# compare: 4 variants x 4 levels, interrupted once two configurations are done.
sweep="$scene --shading flat,gouraud,phong,blinn-phong --tessellations 8,16,32,64 --size 64x64 --frames 3 --sweep-light 0 --no-charts"
for sig in INT TERM; do
  log="$root/log-$sig"  # a log of its own: the last one's text would be seen before this run starts
  : >"$log"
  $shadelab compare $sweep --out "$root/cmp-$sig" >/dev/null 2>"$log" &
  pid=$!
  wait_done "$root/cmp-$sig" 2
  seen=$(staged "$root/cmp-$sig")
  kill -$sig "$pid"
  wait "$pid"; rc=$?; pid=""
  want=130; [ $sig = TERM ] && want=143
  [ $rc = $want ] || { cat "$log"; fail "compare, SIG$sig: exit code $rc, expected $want"; }
  grep -q "shadelab: interrupted by SIG$sig after [0-9]* of 16 configurations: $root/cmp-$sig holds those" "$log" ||
    { cat "$log"; fail "compare, SIG$sig: no line saying how far it got"; }
  f="$root/cmp-$sig/results.json"
  [ "$(json "$f" 'd["complete"]')" = False ] || fail "compare, SIG$sig: not marked incomplete"
  done_n=$(json "$f" 'd["done"]'); rows=$(json "$f" 'len(d["rows"])')
  # The signal came once `seen` were done, while the next ran (or, the count and the signal a moment
  # apart, the one after): it stops after that one, long before the 16th.
  [ "$done_n" -ge "$seen" ] && [ "$done_n" -le $((seen + 2)) ] && [ "$rows" = "$done_n" ] ||
    fail "compare, SIG$sig: $rows rows for $done_n configurations done, $seen seen done at the signal"
  [ "$(json "$f" 'd["configurations"]')" = 16 ] || fail "compare, SIG$sig: the configurations' count"
  [ "$(($(wc -l <"$root/cmp-$sig/results.csv") - 1))" = "$done_n" ] || fail "compare, SIG$sig: the CSV's rows"
  [ "$(ls "$root/cmp-$sig/images" | grep -c -- '-t[0-9]*\.png$')" = "$done_n" ] || fail "compare, SIG$sig: the images"
done
no_leftovers "$root"

# --merge refuses the interrupted shard, and takes the same shard once it is whole.
: >"$root/log"
$shadelab compare $sweep --shard 0/2 --out "$root/s0" >/dev/null 2>"$root/log" &
pid=$!
wait_done "$root/s0" 1
kill -INT "$pid"; wait "$pid"; rc=$?; pid=""
[ $rc = 130 ] || { cat "$root/log"; fail "shard 0: exit code $rc"; }
$shadelab compare $sweep --quiet --shard 1/2 --out "$root/s1" >/dev/null 2>&1 || fail "shard 1"
$shadelab compare --merge "$root/s0" "$root/s1" --out "$root/merged" --no-charts >"$root/log" 2>&1; rc=$?
[ $rc = 2 ] && grep -q "s0/results.json: an incomplete shard (interrupted after [0-9]* of 8 configurations): run it again" "$root/log" ||
  { cat "$root/log"; fail "an incomplete shard merged (exit code $rc)"; }
[ -e "$root/merged" ] && fail "a refused merge made its folder"
$shadelab compare $sweep --quiet --shard 0/2 --out "$root/s0" >/dev/null 2>&1 || fail "shard 0 again"
$shadelab compare --merge "$root/s0" "$root/s1" --out "$root/merged" --no-charts >/dev/null 2>&1 || fail "the merge of whole shards"
[ "$(json "$root/merged/results.json" 'd["complete"]')" = True ] || fail "the merge is not marked complete"

# bench: the pixel sweep in three variants, stopped by SIGTERM after its first run.
: >"$root/log"
$shadelab bench --frames 300 --warmup 1 --groups pixels --max-size 1024 --shading flat,gouraud,phong --no-charts \
    --out "$root/bench" >/dev/null 2>"$root/log" &
pid=$!
wait_for "$root/log" "pixels"
kill -TERM "$pid"; wait "$pid"; rc=$?; pid=""
[ $rc = 143 ] || { cat "$root/log"; fail "bench: exit code $rc, expected 143"; }
grep -q "shadelab: interrupted by SIGTERM after [0-9]* of 9 runs: $root/bench holds those" "$root/log" || { cat "$root/log"; fail "bench: no line"; }
f="$root/bench/bench.json"
[ "$(json "$f" 'd["complete"]')" = False ] || fail "bench: not marked incomplete"
# The signal came while the second run went on: it stops after that one, not at the end of its size.
done_n=$(json "$f" 'd["done"]')
[ "$(json "$f" 'len(d["results"])')" = "$done_n" ] && [ "$done_n" -ge 1 ] && [ "$done_n" -le 2 ] || fail "bench: $done_n runs done"
[ -s "$root/bench/table.txt" ] || fail "bench: no table"
no_leftovers "$root"

# render: SIGINT at seeded times across a 1024x1024 render over an old PNG, and inside its write
# (hold_writes.sh holds the PNG's write and each fsync): exit 130 (or 0, if it had finished), the old
# bytes or the complete PNG, and never a temporary file. The signal's default action would have left
# the temporary file of a write it cut short.
$shadelab render --size 16x16 --output "$root/old.png" || fail "the old render"
$shadelab render --size 1024x1024 --output "$root/new.png" || fail "the full render"
old=$(sha256sum <"$root/old.png"); new=$(sha256sum <"$root/new.png")
mkdir "$root/r"
for delay in 0.3 0.9 w0.1 w0.35; do
  cp "$root/old.png" "$root/r/keep.png"
  case $delay in
    w*) delay=${delay#w}
        env --default-signal=INT "$(dirname "$0")/hold_writes.sh" "$shadelab_arg" render --size 1024x1024 \
          --output "$root/r/keep.png" >/dev/null 2>"$root/log" &
        tracer=$!; sleep 0.05; pid=$(pgrep -P "$tracer")
        until ls -A "$root/r" | grep -q tmp- || ! kill -0 "$tracer" 2>/dev/null; do sleep 0.01; done ;;
    *)  $shadelab render --size 1024x1024 --frames 4 --output "$root/r/keep.png" >/dev/null 2>"$root/log" &
        pid=$! tracer=$! ;;
  esac
  sleep "$delay"
  kill -INT "$pid" 2>/dev/null
  wait "$tracer"; rc=$?; pid=""
  got=$(sha256sum <"$root/r/keep.png")
  what=other; [ "$got" = "$old" ] && what=old; [ "$got" = "$new" ] && what=new
  # Stopped: exit 130, and the old PNG, or the new one if the signal came after its rename. Finished: 0.
  case "$rc $what" in
    "130 old"|"130 new"|"0 new") ;;
    *) cat "$root/log"; fail "render, SIGINT $delay s in: exit code $rc, and keep.png is $what" ;;
  esac
  [ "$(ls -A "$root/r")" = keep.png ] || { ls -A "$root/r"; fail "render, SIGINT $delay s in: left a file"; }
done
echo ok
