#!/bin/sh
# Bit-exactness of the vision kernels on the simulated Blackfin:
#   run_check.sh ORGSIM_RUN VISION_CHECK_ELF VISION_CHECK_HOST IMAGE WORKDIR
# prepares the inputs from IMAGE, runs the suite under orgsim-run (sandbox
# WORKDIR/sb: inputs in sb/in, outputs in sb/out) and on the host
# (WORKDIR/host), compares every output file byte for byte and names each
# kernel whose output differs or is missing. Prints the simulator's CYCLES
# delta of each kernel's calls.
set -u
if [ $# -ne 5 ]; then
  echo "usage: $0 ORGSIM_RUN VISION_CHECK_ELF VISION_CHECK_HOST IMAGE WORKDIR" >&2
  exit 2
fi
sim=$1 elf=$2 host=$3 image=$4 work=$5

# Every group at QQVGA; camera-format conversions, labelling and the LED/dock
# pipelines (whose thresholds are the thesis' QVGA ones) again at QVGA.
full=160x120
subset_size=320x240
subset=colour,downscale,label,led_dock

rm -rf "$work"
mkdir -p "$work/sb/in" "$work/sb/out" "$work/host" || exit 2
"$host" prepare "$image" "$work/sb/in" $full $subset_size || exit 2

status=0
"$sim" --sandbox "$work/sb" "$elf" all $full > "$work/bfin.log" 2> "$work/bfin.err"
rc=$?
"$sim" --sandbox "$work/sb" "$elf" $subset $subset_size >> "$work/bfin.log" 2>> "$work/bfin.err"
rc2=$?
if [ $rc -ne 0 ] || [ $rc2 -ne 0 ]; then
  echo "FAIL: vision_check.elf on orgsim-run exited with $rc / $rc2:"
  cat "$work/bfin.err"
  status=1
fi
"$host" run "$work/sb/in" "$work/host" all $full > "$work/host.log" &&
  "$host" run "$work/sb/in" "$work/host" $subset $subset_size >> "$work/host.log" || {
  echo "FAIL: vision_check_host run failed"
  exit 1
}

same=0 differ=0
for h in "$work"/host/*.bin; do
  [ -f "$h" ] || continue
  f=$(basename "$h")
  kernel=${f%.bin}
  b="$work/sb/out/$f"
  count=$(awk -v k="${kernel%_*}" -v s="${kernel##*_}" '$2 == k && $3 == s { print $7 }' "$work/bfin.log")
  if [ ! -f "$b" ]; then
    echo "DIFFERS: $kernel (no output from the simulated run)"
    differ=$((differ + 1))
  elif cmp -s "$h" "$b"; then
    printf 'same     %-28s CYCLES %s\n' "$kernel" "${count:-?}"
    same=$((same + 1))
  else
    echo "DIFFERS: $kernel ($(cmp "$h" "$b" 2>&1 | head -n 1))"
    differ=$((differ + 1))
  fi
done
for b in "$work"/sb/out/*.bin; do
  [ -f "$b" ] || continue
  [ -f "$work/host/$(basename "$b")" ] || { echo "DIFFERS: $(basename "$b" .bin) (no host output)"; differ=$((differ + 1)); }
done
echo "vision kernels bit-identical on orgsim-run: $same outputs; differing or missing: $differ"
[ $same -gt 0 ] && [ $differ -eq 0 ] || status=1
exit $status
