#!/usr/bin/env bash
# bfin-elf-gcc -mcpu=bf537 links with -msim and for the board; the -msim
# program prints correctly under the reference simulator.
set -euo pipefail
tc=$1 src=$2 expected=$3
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
"$tc/bin/bfin-elf-gcc" -mcpu=bf537 -msim -O2 -o "$d/hello.elf" "$src"
"$tc/bin/bfin-elf-gcc" -mcpu=bf537 -O2 -o "$d/hello-board.elf" "$src"
"$tc/bin/bfin-elf-readelf" -h "$d/hello-board.elf" | grep -q 'Blackfin'
"$tc/bin/bfin-elf-run" "$d/hello.elf" >"$d/out"
diff -u "$expected" "$d/out"
