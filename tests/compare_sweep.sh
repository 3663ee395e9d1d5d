#!/bin/sh
# The trimmed sweep CI runs: one scene, two variants (plus a user variant), two levels, 64x64; then the
# same sweep in two shards, merged. Checks that every output the contract names is written.
#   compare_sweep.sh SHADELAB OUT_DIR SCENE VARIANT_FRAG
set -u
shadelab=$1; out=$2; scene=$3; variant=$4
rm -rf "$out"
fail() { echo "FAIL: $*"; exit 1; }
# columns CSV NAME...: the named columns of each row, header first, found by name in the header.
columns() {
  file=$1; shift
  awk -F, -v names="$*" 'NR == 1 { n = split(names, want, " ")
      for (i = 1; i <= n; i++) { for (c = 1; c <= NF; c++) if ($c == want[i]) at[i] = c
        if (!at[i]) { print "no column " want[i] > "/dev/stderr"; exit 1 } } }
    { line = $at[1]; for (i = 2; i <= n; i++) line = line "," $at[i]; print line }' "$file"
}
common="--shading gouraud,phong --variant $variant --tessellations 8,16 --size 64x64 --frames 1 --sweep-light 6 --quiet"
"$shadelab" compare "$scene" $common --target-error 0.05 --out "$out/full" >"$out.log" 2>&1 || { cat "$out.log"; fail "sweep exited $?"; }
grep -q "cheapest configuration with RMSE <= 0.05" "$out.log" || fail "no recommendation printed"
for f in results.csv results.json report.html images; do [ -e "$out/full/$f" ] || fail "missing $f"; done
# Charts need Debian's matplotlib; without it the run says so and still writes CSV and JSON.
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  for f in error_vs_time error_vs_triangles stability; do
    [ -s "$out/full/$f.png" ] && [ -s "$out/full/$f.svg" ] || fail "missing chart $f"
  done
fi
rows=$(($(wc -l <"$out/full/results.csv") - 1))
[ "$rows" = 6 ] || fail "expected 6 rows (3 variants x 2 levels), got $rows"
head -1 "$out/full/results.csv" | grep -q "^scene,shading,tessellation,detail,geometric_error_px,triangles,wall_ms,gpu_ms,vertex_invocations,fragment_invocations,rmse,psnr,max_err,p99_err,over_2,over_8,peak_err,centroid_px,coverage_mismatch" || fail "CSV columns"
grep -q "^highlight,gouraud,8,,,48," "$out/full/results.csv" || fail "a primitive's row has a detail: $(grep gouraud,8 "$out/full/results.csv")"
grep -q '"recommendation"' "$out/full/results.json" || fail "no recommendation in the JSON"
grep -q '"metrics": "gpu"' "$out/full/results.json" || fail "the metrics pass did not measure the sweep"
# The CPU's metrics, the pass's oracle, still run the whole sweep, and agree on its counts.
"$shadelab" compare "$scene" $common --target-error 0.05 --metrics cpu --no-charts --out "$out/cpu" >"$out.log" 2>&1 || { cat "$out.log"; fail "cpu sweep exited $?"; }
grep -q '"metrics": "cpu"' "$out/cpu/results.json" || fail "--metrics cpu did not measure on the CPU"
counts="scene shading tessellation over_2 over_8 coverage_mismatch compared_pixels nonfinite_pixels"
gpu_counts=$(columns "$out/full/results.csv" $counts) && cpu_counts=$(columns "$out/cpu/results.csv" $counts) || fail "CSV columns"
[ "$gpu_counts" = "$cpu_counts" ] || fail "the GPU's and the CPU's counts differ: $gpu_counts against $cpu_counts"
ls "$out/full/images" | grep -q "gouraud-t8-heat.png" || fail "no heat map"
# Shards: 0/2 and 1/2 together hold every row, and --merge joins them.
"$shadelab" compare "$scene" $common --shard 0/2 --out "$out/s0" --no-charts >/dev/null || fail "shard 0"
"$shadelab" compare "$scene" $common --shard 1/2 --out "$out/s1" --no-charts >/dev/null || fail "shard 1"
[ $(($(wc -l <"$out/s0/results.csv") - 1)) = 3 ] || fail "shard 0 should have 3 rows"
"$shadelab" compare --merge "$out/s0" "$out/s1" --out "$out/merged" --no-charts >/dev/null || fail "merge"
[ $(($(wc -l <"$out/merged/results.csv") - 1)) = 6 ] || fail "merged should have 6 rows"
# A shard named twice, or a shard of another sweep, is refused rather than joined.
"$shadelab" compare --merge "$out/s0" "$out/s0" --out "$out/twice" --no-charts >"$out.log" 2>&1
[ $? = 2 ] && grep -q "is also in $out/s0/results.json" "$out.log" || { cat "$out.log"; fail "a shard merged twice"; }
"$shadelab" compare "$scene" --shading gouraud,phong --tessellations 8,16 --size 32x32 --frames 1 --sweep-light 0 --quiet --shard 1/2 --out "$out/s1-32" --no-charts >/dev/null || fail "shard 1 at 32x32"
"$shadelab" compare --merge "$out/s0" "$out/s1-32" --out "$out/mixed" --no-charts >"$out.log" 2>&1
[ $? = 2 ] && grep -q "its width is 32, but" "$out.log" || { cat "$out.log"; fail "shards of two sweeps merged"; }
# A merge of part of a sweep, of shards of sweeps with other variants, or with options that choose a
# sweep, once gave an incomplete or mixed report and exit 0.
"$shadelab" compare --merge "$out/s0" --out "$out/half" --no-charts >"$out.log" 2>&1
[ $? = 2 ] && grep -q "shard 1/2 is missing (1 of 2 given)" "$out.log" || { cat "$out.log"; fail "half a sweep merged"; }
"$shadelab" compare "$scene" --shading gouraud --variant "$variant" --tessellations 8,16 --size 64x64 --frames 1 --sweep-light 6 --quiet \
  --shard 1/2 --out "$out/s1-gouraud" --no-charts >/dev/null || fail "shard 1 of gouraud alone"
"$shadelab" compare --merge "$out/s0" "$out/s1-gouraud" --out "$out/other-variants" --no-charts >"$out.log" 2>&1
[ $? = 2 ] && grep -q "its variants is" "$out.log" || { cat "$out.log"; fail "shards of other variants merged"; }
"$shadelab" compare --merge "$out/s0" "$out/s1" --shard 0/2 --out "$out/with-shard" --no-charts >"$out.log" 2>&1
[ $? = 2 ] && grep -q "^shadelab: --merge joins the shards' results as they are" "$out.log" || { cat "$out.log"; fail "--merge with --shard"; }
mkdir -p "$out/not-results"; echo '{}' >"$out/not-results/results.json"
"$shadelab" compare --merge "$out/not-results" --out "$out/not-merged" --no-charts >"$out.log" 2>&1
[ $? = 2 ] && grep -q "not the results.json of shadelab compare" "$out.log" || { cat "$out.log"; fail "a results.json without rows merged"; }
# A shard can hold no rows (more shards than configurations). Its short results.json once sat in the
# stream's buffer while the chart script read an empty file, and no report was written.
mkdir -p "$out/no-rows"; echo '{"rows": []}' >"$out/no-rows/results.json"
"$shadelab" compare --merge "$out/no-rows" --out "$out/empty-merge" >"$out.log" 2>&1 || { cat "$out.log"; fail "merge of no rows"; }
[ -s "$out/empty-merge/report.html" ] && ! grep -q "charts failed" "$out.log" || { cat "$out.log"; fail "no report for a merge of no rows"; }
# A variant with NaN on half its pixels, alone in the sweep: counted, and not recommended, though its
# RMSE (0.71, each NaN pixel weighing 1) is within this loose target.
"$shadelab" compare "$scene" --shading "" --variant "$(dirname "$0")/data/variants/nan_left_half.frag" --tessellations 8 \
  --size 64x64 --frames 1 --sweep-light 0 --target-error 0.9 --quiet --no-charts --out "$out/nan" >"$out.log" 2>&1 || { cat "$out.log"; fail "nan sweep"; }
nan_row=$(columns "$out/nan/results.csv" scene shading tessellation nonfinite_pixels compared_pixels) || fail "CSV columns"
nan_row=$(echo "$nan_row" | grep "^highlight,nan_left_half,8,")
[ "$(echo "$nan_row" | awk -F, '{print ($4 > 100 && $4 < $5)}')" = 1 ] || fail "NaN pixels not counted (nonfinite, compared): $nan_row"
grep -q "highlight        none of the swept configurations meets the target" "$out.log" || { cat "$out.log"; fail "a variant with NaN was recommended"; }
# A variant is named by its file, and the report escapes the name wherever it shows it (an image's
# caption once held it raw, so a file named like a tag became one).
mkdir -p "$out/html"; cp "$variant" "$out/html/<i>odd.frag"
"$shadelab" compare "$scene" --shading "" --variant "$out/html/<i>odd.frag" --tessellations 8 --size 32x32 --frames 1 \
  --sweep-light 0 --quiet --out "$out/html/run" >"$out.log" 2>&1 || { cat "$out.log"; fail "sweep of an odd name"; }
grep -q "&lt;i&gt;odd t8" "$out/html/run/report.html" && ! grep -q "<i>odd" "$out/html/run/report.html" || fail "a variant's name unescaped in the report"
# A mesh from a file is swept on its level of detail, against itself as authored: Phong at detail 1 is
# its own reference (RMSE 0), and no tessellation applies to it. A scene of a sphere and the mesh
# sweeps each on its own axis at the same step.
obj="$(dirname "$0")/data/icosphere.obj"
"$shadelab" compare "$obj" --shading gouraud,phong --details 1,1/4 --size 64x64 --frames 1 --sweep-light 4 --quiet --no-charts \
  --out "$out/mesh" >"$out.log" 2>&1 || { cat "$out.log"; fail "mesh sweep exited $?"; }
[ $(($(wc -l <"$out/mesh/results.csv") - 1)) = 4 ] || fail "expected 4 rows (2 variants x 2 details)"
grep -q "^icosphere,phong,,1,0,320,.*,0,999.000,0,0,0,0,0,0.0000,0,[0-9]*,[0-9]*,[0-9]*,phong as authored,0,[0-9.]*,[0-9.]*,[0-9]*$" "$out/mesh/results.csv" ||
  fail "phong at detail 1 is not its own reference: $(grep '^icosphere,phong,,1,' "$out/mesh/results.csv")"
grep -q "^icosphere,gouraud,,0.25,[0-9.]*,80," "$out/mesh/results.csv" || fail "no row at detail 1/4 of 80 triangles"
ls "$out/mesh/images" | grep -q "^icosphere-gouraud-d0.25-heat.png$" || fail "no heat map at detail 1/4"
grep -q '"detail": 0.25' "$out/mesh/results.json" || fail "the light arc's detail"
grep -q "icosphere        phong        detail 1 (320 triangles" "$out.log" || { cat "$out.log"; fail "no level of detail per variant printed"; }
mkdir -p "$out/mixed-scene"; printf '{"objects": [{"mesh": {"primitive": "sphere"}, "translate": [-1.2, 0, 0]},
  {"mesh": {"file": "%s"}, "translate": [1.2, 0, 0]}]}' "$(cd "$(dirname "$obj")" && pwd)/icosphere.obj" >"$out/mixed-scene/both.json"
"$shadelab" compare "$out/mixed-scene/both.json" --shading phong --tessellations 8,16,32 --details 1,1/4 --size 64x64 --frames 1 \
  --sweep-light 0 --quiet --no-charts --out "$out/mixed-scene/run" >"$out.log" 2>&1 || { cat "$out.log"; fail "mixed sweep exited $?"; }
steps=$(columns "$out/mixed-scene/run/results.csv" scene shading tessellation detail) || fail "CSV columns"
steps=$(echo "$steps" | tail -n +2 | tr '\n' ' ')
[ "$steps" = "both,phong,8,0.25 both,phong,16,1 both,phong,32,1 " ] || fail "mixed steps: $steps"
grep -q "phong at tessellation 128 with meshes from files as authored" "$out/mixed-scene/run/results.csv" || fail "mixed reference"
echo ok
