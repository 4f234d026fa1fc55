#!/usr/bin/env bash
# Runs spacetime-tool on one malformed setup and checks that it fails the way the case says.
#
#   check_case.sh TOOL CASE RESULTS_DIR
#
# CASE is a setup file whose first line is its expectation,
#     <!-- expect: [FILE ]line N: SUBSTRING -->
# or, for a setup that cannot carry it (an empty or missing file), CASE.expect holds that line.
# A second line "<!-- args: ARGS -->" gives command-line options put before the setup (a lowered
# --limit, so that a case of "too many" stays small).
# FILE (default: CASE itself) is the file the error must name, relative to CASE's folder (a
# model the setup points to); N is the line it must name (0: the file as a whole, no line).
#
# Passes when: the tool exits with 2 (an input error; not 0, not a crash or signal, not a hang);
# stderr, apart from log lines starting with '[', is exactly one line; that line contains
# "FILE:N: error:" (or "FILE: error:" for N = 0) and SUBSTRING; and RESULTS_DIR, passed as
# --results-dir, was not created.
set -u

tool=$1
case_file=$2
results=$3

fail() {
  echo "FAIL: $(basename "$case_file"): $*" >&2
  [ -n "${stderr_text+x}" ] && printf 'stderr was:\n%s\n' "$stderr_text" >&2
  exit 1
}

if [ -f "$case_file.expect" ]; then
  expect_line=$(head -n 1 "$case_file.expect")
else
  [ -f "$case_file" ] || { echo "FAIL: neither $case_file nor $case_file.expect exists" >&2; exit 1; }
  expect_line=$(head -n 1 "$case_file")
fi
extra_args=()
if [ -f "$case_file" ]; then
  args_re='^<!-- args: (.*) -->[[:space:]]*$'
  args_line=$(sed -n 2p "$case_file")
  [[ $args_line =~ $args_re ]] && read -r -a extra_args <<<"${BASH_REMATCH[1]}"
fi
re='^<!-- expect: (([^ ]+) )?line ([0-9]+): (.*) -->[[:space:]]*$'
[[ $expect_line =~ $re ]] || fail "first line is not '<!-- expect: [FILE ]line N: SUBSTRING -->': $expect_line"
named_file=${BASH_REMATCH[2]:-$(basename "$case_file")}
line=${BASH_REMATCH[3]}
substring=${BASH_REMATCH[4]}
if [ "$line" -eq 0 ]; then location="$named_file: error:"; else location="$named_file:$line: error:"; fi

rm -rf "$results"
stdout_file=$(mktemp)
stderr_file=$(mktemp)
trap 'rm -f "$stdout_file" "$stderr_file"' EXIT
timeout 120 "$tool" "${extra_args[@]}" --results-dir "$results" "$case_file" >"$stdout_file" 2>"$stderr_file"
rc=$?
stderr_text=$(cat "$stderr_file")

[ "$rc" -eq 124 ] && fail "the tool did not finish within 120 s"
[ "$rc" -ge 128 ] && fail "the tool crashed (exit code $rc: signal $((rc - 128)))"
[ "$rc" -eq 0 ] && fail "the tool accepted the input (exit code 0)"
[ "$rc" -eq 2 ] || fail "exit code $rc, expected 2 (an input error)"

# The error is the one stderr line that is not a log line.
mapfile -t error_lines < <(grep -v '^\[' "$stderr_file")
[ "${#error_lines[@]}" -eq 1 ] || fail "expected one error line on stderr, found ${#error_lines[@]}"
error=${error_lines[0]}
[[ $error == "$location"* || $error == *"/$location"* ]] || fail "the error does not name '$location'"
[[ $error == *"$substring"* ]] || fail "the error does not contain '$substring'"
[ -e "$results" ] && fail "an input error still created the results directory $results"

echo "ok: $error"
exit 0
