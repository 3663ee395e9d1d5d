#!/bin/sh
# LP_NUM_THREADS=1 and 2 must give the same picture: lavapipe bins by tiles, and each pixel is still
# shaded by the same code on the same inputs. Compares the PNGs byte for byte, for each variant.
set -eu
shadelab=$1; out=$2
mkdir -p "$out"
for shading in flat gouraud phong blinn-phong; do
  LP_NUM_THREADS=1 "$shadelab" render --shading "$shading" --size 200x150 --output "$out/threads1-$shading.png"
  LP_NUM_THREADS=2 "$shadelab" render --shading "$shading" --size 200x150 --output "$out/threads2-$shading.png"
  cmp "$out/threads1-$shading.png" "$out/threads2-$shading.png" || { echo "$shading differs between 1 and 2 threads"; exit 1; }
done
echo "identical with 1 and 2 raster threads"
