#!/bin/sh
# Real models as a user loads them: `shadelab render` on every OBJ file of Debian's assimp-testmodels
# and on glmark2-data's bunny, each with a time limit. The pass rule: a file either renders (exit 0,
# covering at least one pixel, nothing on stderr) or is refused (exit 2, one line on stderr that names
# the file). A crash, a hang, any other exit, or a picture with no object in it is a failure.
#   obj_corpus.sh SHADELAB OUT_DIR
# Prints one row per file (file, exit, covered pixels or the message), then the count of failures.
# Exits 77 (skipped) where assimp-testmodels is not installed. Two files render at a time: most of a
# render's time here is Vulkan's start, which waits more than it computes.
set -u
shadelab=$1; out=$2
limit=60  # seconds a file may take; each takes under 1 s here
size=96x96
if ! files=$(dpkg -L assimp-testmodels 2>/dev/null | grep -i '\.obj$'); then
  echo "skipped: assimp-testmodels is not installed (tools/install-deps.sh installs it)"
  exit 77
fi
bunny=/usr/share/glmark2/models/bunny.obj
[ -f "$bunny" ] && files="$files
$bunny"
rm -rf "$out"; mkdir -p "$out/rows"

# Renders file $1 as the $2-th and writes its row to rows/$2.
check() {
  file=$1; n=$2
  png="$out/$n-$(basename "${file%.*}").png"
  timeout -k 5 "$limit" "$shadelab" render --stats --size "$size" --output "$png" "$file" >"$out/$n.stdout" 2>"$out/$n.stderr"
  rc=$?
  covered=$(sed -n 's/^ *"covered_pixels": \([0-9]*\).*/\1/p' "$out/$n.stdout")
  lines=$(wc -l <"$out/$n.stderr")
  case $rc in
    0) if [ -n "$covered" ] && [ "$covered" -gt 0 ] && [ "$lines" = 0 ]; then
         outcome="covered_pixels $covered"
       else
         outcome="FAIL: exit 0 with covered_pixels '$covered' and $lines lines on stderr: $(head -c 300 "$out/$n.stderr")"
       fi ;;
    2) if [ "$lines" = 1 ] && grep -qF -- "$file" "$out/$n.stderr"; then
         outcome=$(cat "$out/$n.stderr")
       else
         outcome="FAIL: exit 2 with $lines lines on stderr, which must be one naming the file: $(head -c 300 "$out/$n.stderr")"
       fi ;;
    124|137) outcome="FAIL: still running after $limit s" ;;
    *) outcome="FAIL: exit $rc: $(head -c 300 "$out/$n.stderr")" ;;
  esac
  printf '%s\t%s\t%s\n' "$file" "$rc" "$outcome" >"$out/rows/$n"
  rm -f "$out/$n.stdout" "$out/$n.stderr"
}

count=0
for file in $files; do
  count=$((count + 1))
  check "$file" "$(printf %03d $count)" &
  [ $((count % 2)) = 0 ] && wait
done
wait
cat "$out"/rows/*
failures=$(cat "$out"/rows/* | grep -c '	FAIL: ')
echo "$count files, $failures failing the pass rule (pictures in $out)"
[ "$failures" = 0 ]
