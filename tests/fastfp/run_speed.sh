#!/bin/sh
# Cycles of the float benchmark with orgsim_fastfp and with libgcc's soft
# float, cycle model on:
#   run_speed.sh ORGSIM_RUN FASTFP_BENCH_ELF LIBGCC_BENCH_ELF
# Prints each build's per-kernel CYCLES lines and total cycles (--stats) and
# the ratio libgcc / fastfp per kernel and in total. Fails if a run fails,
# the fastfp build is not faster in total, or one operation's kernel (op_*,
# divide: 10k calls of one routine each) is less than MIN_RATIO times faster
# than libgcc's (docs/vision.md "Fast floating point": a routine that fell
# back to a slow path shows there, not in the total).
set -u
if [ $# -ne 3 ]; then
  echo "usage: $0 ORGSIM_RUN FASTFP_BENCH_ELF LIBGCC_BENCH_ELF" >&2
  exit 2
fi
sim=$1 fast=$2 slow=$3

run() { # ELF OUT
  "$sim" --timing on --stats "$1" > "$2" 2>&1 || { echo "FAIL: $1:"; cat "$2"; exit 1; }
}
run "$fast" fast.txt
run "$slow" libgcc.txt

total() { awk '$1 == "cycles" { print $2 }' "$1"; }
kernel() { awk -v k="$2" '$1 == k { print $2 }' "$1"; }

echo "orgsim_fastfp:"
grep -v '^ ' fast.txt | grep -v statistics
echo "libgcc soft float:"
grep -v '^ ' libgcc.txt | grep -v statistics
status=0
for k in muladd divide compare_convert op_add op_mul op_lt op_f2i op_i2f; do
  f=$(kernel fast.txt $k) s=$(kernel libgcc.txt $k)
  if [ -z "$f" ] || [ -z "$s" ]; then
    echo "FAIL: no $k line in the output"
    status=1
    continue
  fi
  awk -v k=$k -v f="$f" -v s="$s" 'BEGIN { printf "%-16s libgcc %9d  fastfp %9d  ratio %.2f\n", k, s, f, s / f }'
done
# Minimum ratio libgcc / fastfp per operation (an assumption, documented in
# docs/vision.md: about 60 % of the ratio measured when it was set).
for rule in divide:3.0 op_add:2.4 op_mul:2.9 op_lt:3.0 op_f2i:1.2 op_i2f:2.2; do
  k=${rule%%:*} min=${rule#*:}
  f=$(kernel fast.txt $k) s=$(kernel libgcc.txt $k)
  [ -n "$f" ] && [ -n "$s" ] || continue
  if ! awk -v f="$f" -v s="$s" -v m="$min" 'BEGIN { exit !(s >= m * f) }'; then
    echo "FAIL: $k: orgsim_fastfp is less than $min times faster than libgcc"
    status=1
  fi
done
f=$(total fast.txt) s=$(total libgcc.txt)
if [ -z "$f" ] || [ -z "$s" ]; then
  echo "FAIL: no cycle count in the --stats output"
  exit 1
fi
awk -v f="$f" -v s="$s" 'BEGIN { printf "%-16s libgcc %9d  fastfp %9d  ratio %.2f\n", "whole program", s, f, s / f }'
[ "$f" -lt "$s" ] || { echo "FAIL: orgsim_fastfp is not faster"; status=1; }
exit $status
