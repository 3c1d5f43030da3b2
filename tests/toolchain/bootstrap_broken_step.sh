#!/usr/bin/env bash
# A failing step is named, its log path given, and the exit status is non-zero.
set -uo pipefail
out=$(ORGSIM_EXTRA_PACKAGES=orgsim-no-such-package-xyz "$1/tools/bootstrap" 2>&1)
status=$?
echo "$out"
[ $status -ne 0 ] || { echo "bootstrap succeeded with an unreachable package"; exit 1; }
log=$(sed -n "s/^\[bootstrap\] step 'packages' failed; log: \(.*\)$/\1/p" <<<"$out")
[ -n "$log" ] || { echo "no step name/log path in the output"; exit 1; }
[ -f "$log" ] || { echo "log $log does not exist"; exit 1; }
grep -q 'orgsim-no-such-package-xyz' "$log"
