#!/bin/sh
# check_platform_failure.sh ORGSIM BFIN_DIR WORKDIR
# `orgsim trace record --step N` runs the ladder on the platform in forked
# children (testbench/cli/platform_run.cc). A program that fails there must
# make record fail (exit 1) with the child's exit status and its message,
# and write no trace: firmware/rt_fault.elf (a misaligned load, exit 0x70 =
# 112) put where step 4's ELF is expected, in a copy of the cross build's
# layout. A missing ELF is "not found" (126).
set -u
orgsim=$1 bfin=$2 work=$3
rm -rf "$work" && mkdir -p "$work/bfin/firmware/surf_ladder" || exit 1
cp "$bfin/firmware/rt_fault.elf" "$work/bfin/firmware/surf_ladder/surf_ladder_step4.elf" || exit 1
fail=0
"$orgsim" trace record --step 4 --bfin-dir "$work/bfin" --out "$work/fault.trace" > "$work/fault.txt" 2>&1
rc=$?
if [ $rc -ne 1 ] || ! grep -q "the platform run exited with status 112" "$work/fault.txt" ||
   ! grep -q "unexpected exception" "$work/fault.txt" || [ -e "$work/fault.trace" ]; then
  echo "FAIL: a faulting program: record exited $rc"; cat "$work/fault.txt"; fail=1
else
  echo "ok: a faulting program: exit 1, $(head -1 "$work/fault.txt")"
fi
"$orgsim" trace record --step 5 --bfin-dir "$work/bfin" --out "$work/missing.trace" > "$work/missing.txt" 2>&1
rc=$?
if [ $rc -ne 126 ] || ! grep -q "not found" "$work/missing.txt"; then
  echo "FAIL: a missing program: record exited $rc"; cat "$work/missing.txt"; fail=1
else
  echo "ok: a missing program: exit 126"
fi
exit $fail
