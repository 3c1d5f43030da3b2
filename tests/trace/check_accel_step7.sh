#!/bin/sh
# trace_accel_step7: step 7 (the Hessian response layers on the FPGA
# accelerator) computes what step 6 computes: every digest line (train,
# frames, windows: keypoints, descriptors, matches, inliers, corners) equal,
# line for line; and its detect stages, bus and DMA costs included, take at
# most half of step 6's cycles (traces/README.md, docs/rtl.md).
# usage: check_accel_step7.sh STEP6_TRACE STEP7_TRACE WORKDIR
set -eu
six=$1 seven=$2 work=$3
mkdir -p "$work"
grep '^digest ' "$six" > "$work/digests6"
grep '^digest ' "$seven" > "$work/digests7"
test -s "$work/digests6"
if ! cmp "$work/digests6" "$work/digests7"; then
  echo "FAIL: step 7 digests differ from step 6's" >&2
  diff "$work/digests6" "$work/digests7" >&2 || true
  exit 1
fi
echo "ok: step 7 digests equal step 6 ($(wc -l < "$work/digests7") lines)"
grep '^stage frame[0-9]*\.w[0-9]*\.detect ' "$six" | awk '{print $2, $4}' | sort > "$work/detect6"
grep '^stage frame[0-9]*\.w[0-9]*\.detect ' "$seven" | awk '{print $2, $4}' | sort > "$work/detect7"
test -s "$work/detect6"
join "$work/detect6" "$work/detect7" > "$work/detect"
test "$(wc -l < "$work/detect")" -eq "$(wc -l < "$work/detect6")"
awk '{ r = $3 / $2; printf "%s: %d -> %d cycles (%.2fx)\n", $1, $2, $3, $2 / $3;
       if (r > 0.5) bad = 1 } END { exit bad }' "$work/detect" || {
  echo "FAIL: a detect stage of step 7 is not at least 2x faster than step 6's" >&2
  exit 1
}
