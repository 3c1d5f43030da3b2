#!/bin/sh
# rtl_config_camera_accel: testbench/configs/single_rtl_camera_accel.yaml
# through `orgsim run` (one module on the RTL camera and the FPGA
# accelerator): the program exits 0, a frame's SURF keypoints with the
# accelerator's response layers are the core's byte for byte (and there are
# some), the trace layer agrees, and the accelerator was faster.
# usage: check_camera_accel.sh ORGSIM CONFIG WORKDIR
set -eu
orgsim=$1 config=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
"$orgsim" run "$config" --out "$work/out" > "$work/run.txt" 2>&1 || {
  cat "$work/run.txt" >&2
  echo "FAIL: orgsim run exited with status $?" >&2
  exit 1
}
console=$work/out/console-m1.txt
cat "$console"
grep -q '"exit_status": 0' "$work/out/summary.json" || { echo "FAIL: nonzero exit" >&2; exit 1; }
line=$(grep '^accel: frame 1 keypoints' "$console") || { echo "FAIL: no detector line" >&2; exit 1; }
echo "$line" | awk '{ if ($5 < 1 || $9 != 1 || $13 >= $11) exit 1 }' || {
  echo "FAIL: no keypoints, different keypoints, or the accelerator was not faster" >&2
  exit 1
}
grep -q '^accel: frame 1 trace L 15 samples [1-9][0-9]* mismatches 0$' "$console" || {
  echo "FAIL: trace layer" >&2
  exit 1
}
grep -q '^accel: done frames 1 mismatches 0$' "$console" || { echo "FAIL: mismatches" >&2; exit 1; }
echo "ok: keypoints equal with the accelerator"
