#!/bin/sh
# LP_NUM_THREADS=1 and 2 must give the same picture: lavapipe bins by tiles, and each pixel is still
# shaded by the same code on the same inputs. Compares the PNGs byte for byte, for each variant.
# And the same figures: the metrics pass sums in an order its invocations fix, not lavapipe's threads,
# so compare's every column but the times, and its light arc, have the same bits at 1 and 2 threads.
set -eu
shadelab=$1; out=$2
mkdir -p "$out"
for shading in flat gouraud phong blinn-phong; do
  LP_NUM_THREADS=1 "$shadelab" render --shading "$shading" --size 200x150 --output "$out/threads1-$shading.png"
  LP_NUM_THREADS=2 "$shadelab" render --shading "$shading" --size 200x150 --output "$out/threads2-$shading.png"
  cmp "$out/threads1-$shading.png" "$out/threads2-$shading.png" || { echo "$shading differs between 1 and 2 threads"; exit 1; }
done
echo "identical with 1 and 2 raster threads"
for n in 1 2; do
  # Large enough frames that lavapipe's two threads take the workgroups in turns (a sum in the order they
  # happen to run, as float atomics would take it, then differs between these runs; at 80x60 it did not).
  LP_NUM_THREADS=$n "$shadelab" compare --metrics gpu --shading gouraud,blinn-phong --tessellations 8 --details 1/4 --size 400x300 \
    --frames 1 --sweep-light 6 --quiet --no-charts --out "$out/threads$n-compare" >/dev/null
done
figures() {
  /usr/bin/python3 -c 'import json, sys
doc = json.load(open(sys.argv[1]))
assert doc["metrics"] == "gpu" and len(doc["rows"]) == 14, "not the sweep asked for"
for r in doc["rows"]:
    for timed in ("wall_ms", "wall_ms_p10", "wall_ms_p90", "gpu_ms", "timed_frames"):
        del r[timed]
print(json.dumps([doc["rows"], doc["stability"]], sort_keys=True, indent=0))' "$1"
}
figures "$out/threads1-compare/results.json" >"$out/threads1-figures.json"
figures "$out/threads2-compare/results.json" >"$out/threads2-figures.json"
cmp "$out/threads1-figures.json" "$out/threads2-figures.json" || { echo "compare's figures differ between 1 and 2 threads"; exit 1; }
cmp "$out/threads1-compare/images/torus-gouraud-t8-heat.png" "$out/threads2-compare/images/torus-gouraud-t8-heat.png" ||
  { echo "a heat map differs between 1 and 2 threads"; exit 1; }
echo "compare's figures identical with 1 and 2 threads"
