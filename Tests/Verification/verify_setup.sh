#!/usr/bin/env bash
# Solves one setup and checks that its solution replays by forward dynamics, then checks the
# written solution.sto again with `spacetime-tool verify` (the file's samples interpolated).
#
#   verify_setup.sh TOOL SETUP
#
# Passes when both exit 0. Prints one line per setup:
#   verification: NAME: passed, max |q error| E UNIT (COORDINATE at t = T s), tolerance TOL; verify from solution.sto: ...
set -u
tool=$1
setup=$2
name=$(basename "$setup" .xml)
results=$(mktemp -d "${TMPDIR:-/tmp}/spacetime_verification_${name}.XXXXXX")
trap 'rm -rf "$results"' EXIT

fail() {
  echo "FAIL: $name: $*" >&2
  exit 1
}

out=$(timeout 300 "$tool" --log-level warn --results-dir "$results" "$setup" 2>"$results/stderr")
rc=$?
[ "$rc" -eq 0 ] || fail "spacetime-tool exited $rc: $(grep -v '^\[' "$results/stderr" | head -n 3)"$'\n'"$out"
run_line=$(grep '^verification: ' <<<"$out" | head -n 1)
[ -n "$run_line" ] || fail "no verification line in the tool's output:"$'\n'"$out"
[ -f "$results/verification.sto" ] || fail "no verification.sto"
grep -q '"verification"' "$results/summary.json" || fail "summary.json has no verification object"

verify_out=$(timeout 300 "$tool" --log-level warn verify "$setup" --solution "$results/solution.sto" 2>"$results/verify_stderr")
rc=$?
[ "$rc" -eq 0 ] || fail "spacetime-tool verify exited $rc: $(grep -v '^\[' "$results/verify_stderr" | head -n 3)"
verify_line=${verify_out#"$name: verification "}

echo "verification: $name: ${run_line#verification: }; verify from solution.sto: $verify_line"
exit 0
