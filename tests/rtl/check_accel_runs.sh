#!/bin/sh
# Runs of accel_camera.elf on one module with the FPGA accelerator
# (docs/rtl.md "FPGA vision accelerator"):
#   skip ORGSIM ELF WORK  rtl_accel_skip_quiet_exact: the run with the
#                         accelerator's quiet clocks skipped (the default)
#                         prints exactly what the run that evaluates every
#                         clock prints (core cycles of each stage included)
#                         and ends at the same simulated time and
#                         instruction count
#   bad ORGSIM ELF WORK   rtl_accel_bad_properties: each bad accel property
#                         is refused with exit status 125 and a message
#                         naming it; without the accelerator the program
#                         reports a hardware error, not a host crash; and
#                         with a 25 MHz FPGA the driver's bus timing is too
#                         short for the block's synchroniser: the model
#                         warns of the stale ARDY and the program fails
set -eu
mode=$1 orgsim=$2 elf=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
run() {
  "$orgsim" run --firmware "$elf" --environment operating "$@"
}
case $mode in
skip)
  for q in true false; do
    run --set module.camera.model=rtl --set module.accel.enabled=true \
        --set module.accel.skip_quiet=$q > "$work/$q.txt" 2>&1
    # the last line has the wall time; the rest must be equal
    grep -v ' s wall' "$work/$q.txt" > "$work/$q.cmp"
    sed -n 's/.*simulated \([0-9.]* s\) in .* s wall, \([0-9,]*\) instructions.*/\1 \2/p' \
      "$work/$q.txt" >> "$work/$q.cmp"
  done
  cat "$work/true.cmp"
  grep -q '^accel: done frames 1 mismatches 0$' "$work/true.cmp"
  test "$(wc -l < "$work/true.cmp")" -ge 4
  cmp "$work/true.cmp" "$work/false.cmp"
  echo "ok: skipping quiet clocks changes nothing"
  ;;
bad)
  for kv in module.accel.bank=1 module.accel.irq_pin=PF4 module.accel.irq_pin=PQ3 \
            module.accel.clock=0 module.accel.clock=1GHz module.accel.enabled=maybe; do
    key=${kv%%=*}
    set +e
    run --set module.accel.enabled=true --set "$kv" > "$work/out.txt" 2>&1
    rc=$?
    set -e
    if [ "$rc" -ne 125 ] || ! grep -q "$key" "$work/out.txt"; then
      echo "FAIL: --set $kv: exit $rc" >&2
      cat "$work/out.txt" >&2
      exit 1
    fi
    echo "ok: --set $kv refused: $(tail -1 "$work/out.txt")"
  done
  set +e
  run > "$work/none.txt" 2>&1
  rc=$?
  set -e
  grep -q 'hardware error' "$work/none.txt" || { echo "FAIL: no hardware error" >&2; exit 1; }
  echo "ok: without the accelerator: $(grep 'hardware error' "$work/none.txt" | head -1) (exit $rc)"
  set +e
  run --set module.camera.model=rtl --set module.accel.enabled=true \
      --set module.accel.clock=25MHz > "$work/slow.txt" 2>&1
  rc=$?
  set -e
  if [ "$rc" -eq 0 ] || ! grep -q 'ARDY of the previous access still high' "$work/slow.txt" ||
     ! grep -q 'accel: frame 1: the accelerator failed' "$work/slow.txt"; then
    echo "FAIL: 25 MHz FPGA: exit $rc" >&2
    cat "$work/slow.txt" >&2
    exit 1
  fi
  echo "ok: 25 MHz FPGA: stale ARDY warned, the program fails (exit $rc)"
  ;;
*)
  echo "usage: check_accel_runs.sh skip|bad ORGSIM ELF WORK" >&2
  exit 125
  ;;
esac
