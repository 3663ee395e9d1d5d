#!/bin/sh
# Writes the hostile inputs that are too big or too binary to commit, into the folder $1.
set -eu
dir=$1
mkdir -p "$dir"
: > "$dir/empty.obj"
# a scene to be rendered onto itself
printf '{}\n' > "$dir/scene_copy.json"
# 1 GiB of one "line" (a sparse file: instant to make, no disk used)
rm -f "$dir/huge_one_line.obj"; truncate -s 1G "$dir/huge_one_line.obj"
# 100 KiB on one line, under the size bound but over the line bound
head -c 102400 /dev/zero | tr '\0' '1' | sed 's/^/v /' > "$dir/long_line.obj"
# bytes that are not UTF-8 text: every byte value, twice
i=0; : > "$dir/binary.obj"
while [ $i -lt 2 ]; do
  printf "$(printf '\\%03o' $(seq 0 255))" >> "$dir/binary.obj" 2>/dev/null || true
  i=$((i + 1))
done
mkdir -p "$dir/a_directory.obj"
# a triangle in UTF-16 and UTF-32, with byte order marks, and in UTF-16LE without one
triangle='v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n'
{ printf '\376\377'; printf "$triangle" | iconv -f UTF-8 -t UTF-16BE; } > "$dir/UTF-16BE-marked.obj"
{ printf '\377\376'; printf "$triangle" | iconv -f UTF-8 -t UTF-16LE; } > "$dir/UTF-16LE-marked.obj"
{ printf '\000\000\376\377'; printf "$triangle" | iconv -f UTF-8 -t UTF-32BE; } > "$dir/UTF-32BE-marked.obj"
{ printf '\377\376\000\000'; printf "$triangle" | iconv -f UTF-8 -t UTF-32LE; } > "$dir/UTF-32LE-marked.obj"
printf "$triangle" | iconv -f UTF-8 -t UTF-16LE > "$dir/UTF-16LE.obj"
# Latin-1 text without a face
printf 'v 0 0 0\n# caf\351\n' > "$dir/latin1.obj"
