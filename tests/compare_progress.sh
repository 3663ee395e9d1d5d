#!/bin/sh
# compare's progress on stderr. Into a pipe: no '\r' at all, and one line per scene as it finishes (and
# one for the light arc), in order, each with the steps done so far and its time. On a terminal
# (util-linux's `script` gives it one): the bar, redrawn with '\r', and none of those lines. With
# --quiet: nothing.
#   compare_progress.sh SHADELAB OUT_DIR SCENE_A SCENE_B
set -u
shadelab=$1; out=$2; a=$3; b=$4
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
cr=$(printf '\r')
# Two scenes x one variant x two levels, each scene's timing rounds, and the light arc (at level 16):
# seven steps.
sweep="compare $a $b --shading phong --tessellations 8,16 --size 32x32 --frames 1 --sweep-light 3 --no-charts"
{ "$shadelab" $sweep --out "$out/pipe" 2>&1 >/dev/null; echo $? >"$out/pipe.rc"; } | cat >"$out/pipe.err"
[ "$(cat "$out/pipe.rc")" = 0 ] || { cat "$out/pipe.err"; fail "the sweep into a pipe exited $(cat "$out/pipe.rc")"; }
grep -q "$cr" "$out/pipe.err" && { od -c "$out/pipe.err" | head; fail "a carriage return in piped stderr"; }
# Each scene goes by its file's name, lower case, with '-' for anything else.
name() { basename "$1" .json | tr 'A-Z' 'a-z' | tr -c 'a-z0-9\n' '-'; }
na=$(name "$a"); nb=$(name "$b")
expected=$(printf '%s\n' "shadelab: [2/7] $na done in" "shadelab: [4/7] $nb done in" "shadelab: [5/7] timing $na done in" \
    "shadelab: [6/7] timing $nb done in" "shadelab: [7/7] light arc $na t16 done in")
got=$(sed 's/ done in [0-9][0-9]*\.[0-9] s$/ done in/' "$out/pipe.err")
[ "$got" = "$expected" ] || { cat "$out/pipe.err"; fail "piped progress; expected these lines, each with its time:
$expected"; }
# --quiet: nothing on stderr.
"$shadelab" $sweep --quiet --out "$out/quiet" 2>"$out/quiet.err" >/dev/null || fail "the quiet sweep exited $?"
[ -s "$out/quiet.err" ] && fail "--quiet wrote to stderr: $(cat "$out/quiet.err")"
# A terminal: `script` runs the sweep on a pseudo-terminal and keeps what it showed.
if ! command -v script >/dev/null; then echo "no script(1) (util-linux): the terminal half is skipped"; exit 0; fi
script -qec "'$shadelab' $sweep --out '$out/tty'" "$out/tty.log" </dev/null >/dev/null || fail "the sweep on a terminal exited $?"
grep -q "$cr\[#\{12\}\.\{18\}\] 3/7 " "$out/tty.log" || { od -c "$out/tty.log" | head -40; fail "no bar at 3/7 redrawn with \\r on a terminal"; }
grep -q "$cr\[#\{30\}\] 7/7 done" "$out/tty.log" || fail "the bar does not end at 7/7"
grep -q " done in " "$out/tty.log" && fail "a progress line on a terminal: $(grep " done in " "$out/tty.log")"
echo "progress: a line per scene into a pipe, the bar on a terminal, nothing with --quiet"
