#!/bin/sh
# Resizing the window: run under xvfb_run.sh:  view_resize.sh SHADELAB PNG_COMPARE X11_INPUT OUT_DIR
# The viewer opens at 120x90 and is resized to 200x150 while it runs (swapchain, composite and target
# are recreated); after SIGTERM its last picture must be render's at 200x150, with no validation message.
set -u
shadelab=$1; compare=$2; resize=$3; out=$4
"$shadelab" view --hide-ui --size 120x90 --frames 100000 --screenshot "$out/view-resize.png" &
vpid=$!
trap 'kill "$vpid" 2>/dev/null' EXIT
"$resize" "shadelab view" resize 200 150 || exit 1
sleep 1  # frames keep coming: some are drawn at the new size
"$resize" "shadelab view" resize 160 160 || exit 1
sleep 1
kill -TERM "$vpid"
wait "$vpid"; rc=$?
[ $rc = 0 ] || { echo "viewer exit code $rc"; exit 1; }
"$shadelab" render --size 160x160 --output "$out/view-resize-render.png" || exit 1
"$compare" "$out/view-resize-render.png" "$out/view-resize.png" --max-diff 2
