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
