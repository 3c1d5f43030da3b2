#!/usr/bin/env bash
# A -msim program gives the same stdout and exit status on one platform
# module (orgsim run --firmware, virtual environment) as on the bare ISS.
# Usage: same_as_iss.sh ORGSIM ORGSIM_RUN ELF
set -euo pipefail
orgsim=$1 iss=$2 elf=$3
set +e
want=$("$iss" "$elf"); want_rc=$?
got=$("$orgsim" run --firmware "$elf" --quiet); got_rc=$?
set -e
if [ "$want" != "$got" ] || [ $want_rc != $got_rc ]; then
  echo "orgsim-run (exit $want_rc):"; echo "$want"
  echo "orgsim run --firmware (exit $got_rc):"; echo "$got"
  exit 1
fi
[ -n "$got" ] || { echo "no output at all"; exit 1; }
echo "$got"
