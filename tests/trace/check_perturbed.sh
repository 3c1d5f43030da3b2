#!/bin/sh
# check_perturbed.sh ORGSIM BASELINE RECORDED WORKDIR
# `orgsim trace check` against doctored copies of BASELINE, compared with
# RECORDED (a fresh recording equal to it, tests/trace/CMakeLists.txt):
#   1. BASELINE itself                                  -> exit 0
#   2. one stage's cycles lowered by 50 % (the new run
#      looks twice as slow)                             -> exit 1, "SLOWER"
#   3. the same stage's cycles 1 % lower (within the
#      default 2 % tolerance)                           -> exit 0
#   4. ... and with --tolerance 0.5                     -> exit 1
#   5. one stage's cycles 50 % higher (the new run
#      looks faster: reported, not a failure)           -> exit 0, "faster"
#   6. ... and with --strict                            -> exit 1, "FASTER"
#   7. an output digest changed (a frame's recognised
#      ID flipped; vision bench: a kernel's output)     -> exit 1, "output changed"
#   8. the run's instruction count halved               -> exit 1, "run instructions ... SLOWER"
#   9. a stage missing from the new recording           -> exit 1, "MISSING"
#  10. a stage missing from the baseline (the new run
#      has one more)                                    -> exit 1, "NEW stage"
#  11. a baseline whose run line lacks the instruction
#      count (a statistic is never taken as 0)          -> exit 126
#  12. with `expect` lines (SURF): the baseline's own
#      pass; the expected ID flipped, a corner moved by
#      more than the allowed distance                   -> exit 1, "expectation not met"
set -u
orgsim=$1 baseline=$2 recorded=$3 work=$4
mkdir -p "$work" || exit 1
fail=0

expect() {  # expect STATUS PATTERN FILE [options...]: check FILE against RECORDED
  want=$1 pattern=$2 file=$3
  shift 3
  expect_against "$want" "$pattern" "$file" "$recorded" "$@"
}

expect_against() {  # expect_against STATUS PATTERN FILE AGAINST [options...]
  want=$1 pattern=$2 file=$3 against=$4
  shift 4
  "$orgsim" trace check "$file" --against "$against" "$@" > "$work/out.txt" 2>&1
  got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: check $file --against $against $* exited $got, expected $want"
    cat "$work/out.txt"; fail=1
  elif [ -n "$pattern" ] && ! grep -q "$pattern" "$work/out.txt"; then
    echo "FAIL: check $file $*: no '$pattern' in the report"; cat "$work/out.txt"; fail=1
  else
    echo "ok: check $(basename "$file") --against $(basename "$against") $* -> $got"
  fi
}

# scale STAGE FACTOR OUT: the stage's cycles times FACTOR (integer arithmetic)
scale() {
  awk -v stage="$1" -v f="$2" '
    $1 == "stage" && $2 == stage && $3 == "cycles" { $4 = sprintf("%.0f", int($4 * f)) }
    { print }' "$baseline" > "$3"
}

# The stage to doctor: frame 0's detector (SURF: frame0.detect, step 6
# frame0.w0.detect), else (vision bench) path_finder's first stage.
stage=$(awk '$1 == "stage" && $2 ~ /^frame0\.(w0\.)?detect$/ { print $2; exit }' "$baseline")
[ -n "$stage" ] || stage=$(awk '$1 == "stage" && $2 ~ /^path_finder\./ { print $2; exit }' "$baseline")
[ -n "$stage" ] || { echo "FAIL: no frame0 detector or path_finder stage in $baseline"; exit 1; }

expect 0 " ok$" "$baseline"
scale "$stage" 0.5 "$work/halved.trace"
expect 1 "SLOWER" "$work/halved.trace"
scale "$stage" 0.99 "$work/minus1.trace"
expect 0 "" "$work/minus1.trace"
expect 1 "SLOWER" "$work/minus1.trace" --tolerance 0.5
scale "$stage" 1.5 "$work/plus50.trace"
expect 0 "faster" "$work/plus50.trace"
expect 1 "FASTER than the baseline" "$work/plus50.trace" --strict

if grep -q '^digest frame0 ' "$baseline"; then
  awk '$1 == "digest" && $2 == "frame0" {
         for (i = 3; i < NF; ++i) if ($i == "id") $(i + 1) = 1 - $(i + 1)
       }
       { print }' "$baseline" > "$work/digest.trace"
  expect 1 "output changed: frame0" "$work/digest.trace"
else
  awk -v stage="$stage" '$1 == "digest" && $2 == stage { $4 = "00000000" } { print }' \
    "$baseline" > "$work/digest.trace"
  expect 1 "output changed: $stage" "$work/digest.trace"
fi

awk '$1 == "run" { for (i = 2; i < NF; ++i) if ($i == "insns") $(i + 1) = sprintf("%.0f", int($(i + 1) / 2)) }
     { print }' "$baseline" > "$work/insns.trace"
expect 1 "^run instructions .* SLOWER" "$work/insns.trace"

awk -v stage="$stage" '!($1 == "stage" && $2 == stage)' "$recorded" > "$work/recorded-missing.trace"
expect_against 1 "^$stage  *MISSING in the new trace" "$baseline" "$work/recorded-missing.trace"
awk -v stage="$stage" '!($1 == "stage" && $2 == stage)' "$baseline" > "$work/baseline-missing.trace"
expect 1 "^$stage  *NEW stage" "$work/baseline-missing.trace"

awk '$1 == "run" { sub(/ insns [0-9]+/, "") } { print }' "$baseline" > "$work/no-insns.trace"
expect 126 "unreadable line" "$work/no-insns.trace"

if grep -q '^expect frame0 ' "$baseline"; then
  expect 0 "expectations met" "$baseline"
  awk '$1 == "expect" && $2 == "frame0" { $4 = 1 - $4 } { print }' "$baseline" > "$work/expect-id.trace"
  expect 1 "expectation not met: frame0" "$work/expect-id.trace"
  if grep -q '^expect frame0 id 1 corners ' "$baseline"; then
    # corner 0's x moved by twice the allowed distance
    awk '$1 == "expect" && $2 == "frame0" { $6 = $6 + 2 * $NF } { print }' "$baseline" \
      > "$work/expect-corner.trace"
    expect 1 "expectation not met: frame0 .*corner 0" "$work/expect-corner.trace"
  fi
fi
exit $fail
