#!/usr/bin/env bash
# A second bootstrap with the cache in place reuses the toolchain.
set -euo pipefail
out=$("$1/tools/bootstrap" 2>&1) || { echo "$out"; exit 1; }
echo "$out"
grep -q '^\[bootstrap\] toolchain cached' <<<"$out"
! grep -q 'gcc-newlib' <<<"$out"
