#!/usr/bin/env bash
# Solves one setup and checks that its solution replays by forward dynamics, then checks the
# written solution.sto again with `spacetime-tool verify` (the file's samples interpolated).
#
#   verify_setup.sh TOOL SETUP [RESULTS]
#
# RESULTS (emptied first) keeps the results for the tests that read them (the ctest fixture
# solved_setups); without it they go to a temporary folder, removed at the end.
# Passes when both exit 0 and, with contact, the physics between the points is sound (below).
# Prints one line per setup:
#   verification: NAME: passed: backward error B% of the weight M g (max 1%); replay max |q error| ...; verify from solution.sto: ...
set -u
tool=$1
setup=$2
name=$(basename "$setup" .xml)
if [ $# -ge 3 ]; then
  results=$3
  rm -rf "$results" && mkdir -p "$results" || { echo "FAIL: $name: cannot create $results" >&2; exit 1; }
else
  results=$(mktemp -d "${TMPDIR:-/tmp}/spacetime_verification_${name}.XXXXXX")
  trap 'rm -rf "$results"' EXIT
fi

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

# With contact: the physics between the evaluation points (summary.json's physical_soundness, a
# 1 ms grid) stays sound: no marker more than 1 mm into the ground, no pulling normal force, and
# the friction ratio within the setup's largest friction_coefficient (plus 1e-3: where the normal
# force nearly vanishes the ratio of two tiny forces carries the solver's tolerance).
mu=$(grep -o '<friction_coefficient>[^<]*' "$setup" | sed 's/<friction_coefficient>//' | sort -g | tail -n 1)
soundness=$(python3 - "$results/summary.json" "${mu:-0}" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])).get("physical_soundness", {})
mu = float(sys.argv[2])
if not s.get("has_contact"):
    sys.exit(0)
problems = []
if s["max_penetration"] > 1e-3:
    problems.append("%s %.3g m into the ground at t = %s s" % (s["penetrating_marker"], s["max_penetration"], s["time_of_max_penetration"]))
if s["min_normal_force"] < -1e-6:
    problems.append("normal force %.3g N at t = %s s" % (s["min_normal_force"], s["time_of_min_normal_force"]))
if mu > 0 and s["max_friction_cone_ratio"] > mu + 1e-3:
    problems.append("friction ratio %.4g > %g at t = %s s" % (s["max_friction_cone_ratio"], mu, s["time_of_max_friction_cone_ratio"]))
print("; ".join(problems))
PY
)
[ $? -eq 0 ] || fail "could not read physical_soundness from summary.json"
[ -z "$soundness" ] || fail "physics between the points: $soundness"

# From a copy: `verify` writes its files next to the solution, and the solve's stay as they were.
mkdir -p "$results/verify" && cp "$results/solution.sto" "$results/verify/" || fail "cannot copy solution.sto"
verify_out=$(timeout 300 "$tool" --log-level warn verify "$setup" --solution "$results/verify/solution.sto" 2>"$results/verify_stderr")
rc=$?
[ "$rc" -eq 0 ] || fail "spacetime-tool verify exited $rc: $(grep -v '^\[' "$results/verify_stderr" | head -n 3)"
verify_line=${verify_out#"$name: verification "}

echo "verification: $name: ${run_line#verification: }; verify from solution.sto: $verify_line"
exit 0
