#!/bin/sh
# smoke.sh FUZZER SEEDS WORKDIR RUNS MAX_LEN: RUNS executions of FUZZER starting from
# a fresh copy of the SEEDS corpus; fails on any finding (libFuzzer exits
# non-zero and leaves a crash-*/leak-*/timeout-* file in WORKDIR).
set -eu
fuzzer=$1 seeds=$2 work=$3 runs=$4 max_len=$5
rm -rf "$work"
mkdir -p "$work/corpus"
if [ -d "$seeds" ]; then
  cp "$seeds"/* "$work/corpus/" 2>/dev/null || true
fi
cd "$work"
exec "$fuzzer" -runs="$runs" -seed=1 -max_len="$max_len" -timeout=60 -rss_limit_mb=4096 \
  -reload=0 -print_final_stats=1 corpus
