#!/bin/sh
# shadelab bench, trimmed to a few frames at small sizes: it runs, prints its table, and writes
# bench.json with the keys the charts and the README read. It never checks a speed.
set -eu
shadelab="$1"
out="$2"
rm -rf "$out"
"$shadelab" bench --frames 3 --warmup 1 --groups triangles,pixels,floor --max-triangles 3000 --max-size 256 \
    --shading gouraud,phong --no-charts --out "$out" > "$out.stdout"
grep -q "wall ms" "$out.stdout" || { echo "no table on stdout"; exit 1; }
grep -q "bunny against the floor" "$out.stdout" && { echo "floor summary without a bunny"; exit 1; }
for key in '"machine"' '"target"' '"pipeline_cache"' '"results"' '"floor"' '"ratios"' '"glmark2"' '"wall_ms"' '"gpu_ms"' '"wall_with_queries_ms"' '"cpu_ms"' '"cpu_cores"' '"threads"' '"median"' '"mean"' '"min"' '"max"' \
           '"triangles"' '"pixels"' '"vertex_invocations"' '"sphere-1000"' '"sphere-3000"' '"default-256"' '"empty"' '"fullscreen-quad"'; do
    grep -q "$key" "$out/bench.json" || { echo "bench.json lacks $key"; exit 1; }
done
[ -f "$out/table.txt" ] || { echo "no table.txt"; exit 1; }
# Each requested scene and variant has a row: 2 spheres + 1 size, 2 variants each, empty once, the quad twice.
rows=$(grep -c '"group"' "$out/bench.json")
[ "$rows" -eq 9 ] || { echo "expected 9 results, got $rows"; exit 1; }
# The detail group: a mesh at each level of detail (here the 320-triangle icosphere for the bunny), the
# triangles halving from one level to the next, 320 to 5.
"$shadelab" bench --frames 2 --warmup 1 --groups detail --bunny "$(dirname "$0")/data/icosphere.obj" --shading phong --no-charts \
    --out "$out-detail" > "$out.stdout" || { cat "$out.stdout"; echo "detail group failed"; exit 1; }
tris=$(/usr/bin/python3 -c "import json,sys; print(' '.join(str(r['triangles']) for r in json.load(open(sys.argv[1]))['results']))" "$out-detail/bench.json")
[ "$tris" = "320 160 80 40 20 10 4" ] || { echo "detail levels: $tris"; exit 1; }
grep -q '"bunny-detail-0.25"' "$out-detail/bench.json" || { echo "no level named bunny-detail-0.25"; exit 1; }
"$shadelab" bench --groups nonsense --out "$out-bad" 2>"$out.stderr" && { echo "unknown group accepted"; exit 1; }
grep -q "unknown group" "$out.stderr" || { echo "no message for an unknown group"; exit 1; }
echo ok
