#!/bin/sh
# The viewer driven by mouse and keys, as a person would. Run under xvfb_run.sh:
#   view_input.sh SHADELAB PNG_COMPARE X11_INPUT SCENE OUT_DIR NAME 'UNCHANGED TEXT' X:Y:W:H VIEW_ARG STEP...
# Starts `view SCENE VIEW_ARG` (one word, `-` for none), runs the x11_input STEPs (drags, scrolls),
# then S (save), F12 (screenshot) and Esc (quit). The viewer must exit 0 without validation messages,
# the saved scene must no longer contain UNCHANGED TEXT (what the steps should have changed), and
# `render` of the saved file must match the F12 picture in the region X:Y:W:H (beside the panel and
# away from the light markers).
set -u
shadelab=$1; compare=$2; input=$3; scene=$4; out=$5; name=$6; unchanged=$7; region=$8; view_arg=$9; shift 9
[ "$view_arg" = - ] && view_arg=""
rx=${region%%:*}; rest=${region#*:}; ry=${rest%%:*}; rest=${rest#*:}; rw=${rest%%:*}; rh=${rest#*:}
dir="$out/$name"
rm -rf "$dir"; mkdir -p "$dir"
cd "$dir" || exit 1
"$shadelab" view "$scene" $view_arg --size 480x360 --save "$dir/saved.json" 2>"$dir/stderr" &
vpid=$!
trap 'kill "$vpid" 2>/dev/null' EXIT
# Input only once the viewer is in its loop (it says so when it starts watching shaders/), and has
# drawn a few frames: a click must find the panel and the markers where they will be.
i=0
until grep -q "watching" "$dir/stderr"; do
  kill -0 "$vpid" 2>/dev/null || { echo "viewer exited early"; cat "$dir/stderr"; exit 1; }
  [ $i -lt 400 ] || { echo "the viewer did not start"; exit 1; }
  sleep 0.05; i=$((i + 1))
done
sleep 0.5
"$input" "shadelab view" "$@" wait 200 key s wait 200 key F12 wait 300 key Escape || exit 1
i=0
while kill -0 "$vpid" 2>/dev/null; do
  [ $i -lt 200 ] || { echo "Esc did not end the viewer"; exit 1; }
  sleep 0.05; i=$((i + 1))
done
wait "$vpid"; rc=$?
[ $rc = 0 ] || { echo "viewer exit code $rc"; cat "$dir/stderr"; exit 1; }
[ -f "$dir/saved.json" ] || { echo "S did not save the scene"; exit 1; }
[ -f "$dir/shadelab-view-1.png" ] || { echo "F12 did not write shadelab-view-1.png"; exit 1; }
if grep -q -F -- "$unchanged" "$dir/saved.json"; then echo "still in the saved scene: $unchanged"; exit 1; fi
"$shadelab" render "$dir/saved.json" --size 480x360 --output "$dir/render-saved.png" || exit 1
"$compare" "$dir/render-saved.png" "$dir/shadelab-view-1.png" --region "$rx" "$ry" "$rw" "$rh" --max-diff 2
