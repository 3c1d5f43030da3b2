#!/bin/sh
# check_vision_failure.sh ORGSIM BFIN_DIR WORKDIR
# `orgsim trace record --bench vision` and `orgsim bench vision` run the
# benchmark on the platform in forked children (testbench/cli/
# platform_run.cc). In a copy of the cross build's layout, vision_bench.elf
# is replaced by
#   rt_fault.elf  (a misaligned load, exit 0x70 = 112): both must exit 1 with
#                 the child's status and the runtime's fault report, and
#                 record must write no trace;
# and the real vision_bench.elf in the same layout records a trace whose run
# totals are non-zero (so the copied layout is not what fails). A run that
# measures nothing (path_finder at 160x120 in L1 only: its frames do not fit,
# the program prints only a vb-skip line and exits 0) fails both with exit 1,
# "no measurement", no trace.
set -u
orgsim=$1 bfin=$2 work=$3
rm -rf "$work" && mkdir -p "$work/bfin/firmware" || exit 1
fail=0
try() {  # try PROGRAM NAME KERNEL PLACEMENT: record and bench with PROGRAM as vision_bench.elf
  cp "$bfin/firmware/$1" "$work/bfin/firmware/vision_bench.elf" || exit 1
  args="--kernels $3 --sizes 160x120 --placement $4 --bfin-dir $work/bfin"
  rm -f "$work/$2.trace"
  "$orgsim" trace record --bench vision $args --out "$work/$2.trace" > "$work/$2.record.txt" 2>&1
  record_rc=$?
  "$orgsim" bench vision $args > "$work/$2.bench.txt" 2>&1
  bench_rc=$?
}
try vision_bench.elf vision_bench.elf sobel sdram
if [ $record_rc -ne 0 ] || [ $bench_rc -ne 0 ] ||
   ! grep -q '^run cycles [1-9][0-9]* bundles [1-9][0-9]* insns [1-9]' "$work/vision_bench.elf.trace" ||
   ! grep -q '^stage sobel.160x120.sdram cycles [1-9]' "$work/vision_bench.elf.trace"; then
  echo "FAIL: the real program in the copied layout: record exited $record_rc, bench $bench_rc"
  cat "$work/vision_bench.elf.record.txt" "$work/vision_bench.elf.bench.txt"; fail=1
else
  echo "ok: the real program: recorded, $(grep '^run ' "$work/vision_bench.elf.trace")"
fi
try rt_fault.elf rt_fault.elf sobel sdram
if [ $record_rc -ne 1 ] || ! grep -q "the platform run exited with status 112" "$work/rt_fault.elf.record.txt" ||
   ! grep -q "unexpected exception" "$work/rt_fault.elf.record.txt" || [ -e "$work/rt_fault.elf.trace" ]; then
  echo "FAIL: a faulting program: record exited $record_rc"; cat "$work/rt_fault.elf.record.txt"; fail=1
else
  echo "ok: a faulting program: record exit 1, $(head -1 "$work/rt_fault.elf.record.txt")"
fi
if [ $bench_rc -ne 1 ] || ! grep -q "vision_bench.elf exited with status 112" "$work/rt_fault.elf.bench.txt"; then
  echo "FAIL: a faulting program: bench exited $bench_rc"; cat "$work/rt_fault.elf.bench.txt"; fail=1
else
  echo "ok: a faulting program: bench exit 1"
fi
try vision_bench.elf nothing path_finder l1
if [ $record_rc -ne 1 ] || ! grep -q "the program printed no measurement" "$work/nothing.record.txt" ||
   [ -e "$work/nothing.trace" ]; then
  echo "FAIL: a run without measurements: record exited $record_rc"; cat "$work/nothing.record.txt"; fail=1
else
  echo "ok: a run without measurements: record exit 1"
fi
if [ $bench_rc -ne 1 ] || ! grep -q "no measurements" "$work/nothing.bench.txt"; then
  echo "FAIL: a run without measurements: bench exited $bench_rc"; cat "$work/nothing.bench.txt"; fail=1
else
  echo "ok: a run without measurements: bench exit 1"
fi
exit $fail
