#!/bin/sh
# check_missing_stat.sh ORGSIM ORGSIM_RUN BFIN_DIR WORKDIR
# `orgsim trace record` with orgsim-run behind a filter that drops one line of
# its --stats (instructions): must fail (exit 1) and name the statistic. The
# same recording through an unfiltered wrapper passes, so the wrapper itself
# is not what fails.
set -u
orgsim=$1 run=$2 bfin=$3 work=$4
mkdir -p "$work" || exit 1
for kind in filtered plain; do
  if [ $kind = filtered ]; then drop='^  instructions '; else drop='^NO SUCH LINE$'; fi
  cat > "$work/orgsim-run-$kind" <<EOS
#!/bin/sh
"$run" "\$@" 2> "$work/stderr-\$\$.txt"
rc=\$?
grep -v '$drop' "$work/stderr-\$\$.txt" >&2
rm -f "$work/stderr-\$\$.txt"
exit \$rc
EOS
  chmod +x "$work/orgsim-run-$kind"
done
rec() {  # rec KIND
  ORGSIM_RUN="$work/orgsim-run-$1" "$orgsim" trace record --bench vision --kernels sobel \
    --sizes 160x120 --placement sdram --bfin-dir "$bfin" --out "$work/$1.trace" > "$work/$1.txt" 2>&1
}
fail=0
rec plain
rc=$?
if [ $rc -ne 0 ] || ! grep -q '^run cycles [0-9]* bundles [0-9]* insns [1-9]' "$work/plain.trace"; then
  echo "FAIL: the unfiltered recording exited $rc"; cat "$work/plain.txt"; fail=1
else
  echo "ok: unfiltered wrapper: recorded"
fi
rec filtered
rc=$?
if [ $rc -ne 1 ] || ! grep -q "printed no 'instructions' line" "$work/filtered.txt"; then
  echo "FAIL: without the instructions line, record exited $rc"; cat "$work/filtered.txt"; fail=1
else
  echo "ok: without the instructions line: exit 1, $(cat "$work/filtered.txt")"
fi
exit $fail
