#!/bin/sh
# The viewer's scripted screenshots under Xvfb, checked against the headless renderer.
#   view_screenshot.sh hide|ui SHADELAB PNG_COMPARE OUT_DIR NAME SIZE [SCENE]
# hide: `view --hide-ui` must equal `render` of the same scene and size within 2/255 per channel.
# split VARIANT: `view --hide-ui --split VARIANT`: left of the middle equals `render` of the scene's
#       variant, right of it `render --shading VARIANT`.
# save: `view --hide-ui --save-at-exit`: `render` of the saved scene file equals the view's picture.
# edges: `view --hide-ui --edges` differs from `render` (the lines are drawn) but not in the corners
#       (the background); and draws without validation messages.
# heat: `view --hide-ui --heat`, likewise: a black background (no difference) and a map on the object.
# term TERM SCENE2: `view --term TERM` of the default scene equals `render SCENE2`, the default scene
#       with the other terms' light colours set to 0.
# ui:   with the panel on, the picture must differ from the --hide-ui one where the panel is (top left)
#       and match it far from the panel (bottom right). Any validation message (exit code 3) fails both.
set -u
mode=$1; shadelab=$2; compare=$3; out=$4; name=$5; size=$6; shift 6
here=$(dirname "$0")
w=${size%x*}; h=${size#*x}
run() { "$@"; rc=$?; [ $rc = 0 ] || { echo "exit code $rc from: $*"; exit 1; }; }
if [ "$mode" = split ]; then
  right=$1; shift
  run "$here/xvfb_run.sh" "$shadelab" view "$@" --frames 3 --hide-ui --split "$right" --size "$size" --screenshot "$out/$name-view-split.png"
  run "$shadelab" render "$@" --size "$size" --output "$out/$name-render-left.png"
  run "$shadelab" render "$@" --shading "$right" --size "$size" --output "$out/$name-render-right.png"
  half=$((w / 2))
  run "$compare" "$out/$name-render-left.png" "$out/$name-view-split.png" --region 0 0 $half "$h" --max-diff 2
  run "$compare" "$out/$name-render-right.png" "$out/$name-view-split.png" --region $half 0 $((w - half)) "$h" --max-diff 2
  exit 0
fi
if [ "$mode" = term ]; then
  term=$1; equivalent=$2; shift 2
  run "$here/xvfb_run.sh" "$shadelab" view --frames 3 --hide-ui --term "$term" --size "$size" --screenshot "$out/$name-view-term.png"
  run "$shadelab" render "$equivalent" --size "$size" --output "$out/$name-render-equivalent.png"
  run "$compare" "$out/$name-render-equivalent.png" "$out/$name-view-term.png" --max-diff 2
  exit 0
fi
if [ "$mode" = save ]; then
  run "$here/xvfb_run.sh" "$shadelab" view "$@" --frames 3 --hide-ui --size "$size" --screenshot "$out/$name-view-hide.png" \
      --save "$out/$name-saved.json" --save-at-exit
  run "$shadelab" render "$out/$name-saved.json" --size "$size" --output "$out/$name-render-saved.png"
  run "$compare" "$out/$name-render-saved.png" "$out/$name-view-hide.png" --max-diff 2
  exit 0
fi
run "$here/xvfb_run.sh" "$shadelab" view "$@" --frames 3 --hide-ui --size "$size" --screenshot "$out/$name-view-hide.png"
if [ "$mode" = edges ] || [ "$mode" = heat ]; then
  run "$here/xvfb_run.sh" "$shadelab" view "$@" --frames 3 --hide-ui --$mode --size "$size" --screenshot "$out/$name-view-$mode.png"
  run "$compare" "$out/$name-view-hide.png" "$out/$name-view-$mode.png" --expect-differ
  run "$compare" "$out/$name-view-hide.png" "$out/$name-view-$mode.png" --region 0 0 16 16 --max-diff 0
  exit 0
fi
if [ "$mode" = hide ]; then
  run "$shadelab" render "$@" --size "$size" --output "$out/$name-render.png"
  run "$compare" "$out/$name-render.png" "$out/$name-view-hide.png" --max-diff 2
else
  run "$here/xvfb_run.sh" "$shadelab" view "$@" --frames 3 --size "$size" --screenshot "$out/$name-view-ui.png"
  run "$compare" "$out/$name-view-hide.png" "$out/$name-view-ui.png" --region 16 16 100 60 --expect-differ
  run "$compare" "$out/$name-view-hide.png" "$out/$name-view-ui.png" --region $((w - 64)) $((h - 64)) 64 64 --max-diff 2
fi
