#!/usr/bin/env bash
# Solves every shipped setup as it stands and prints its status, objective (17 significant digits)
# and iterations: the record that a refactoring changed no result, compared before and after.
#   Tests/Benchmarks/setup_fingerprints.sh [build-dir] > fingerprints.txt
set -uo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf '%-30s %-24s %-24s %-5s %-24s %s\n' setup status objective iter 'replay max error' 'residual between points'
for setup in Setups/*.xml; do
  name=$(basename "$setup" .xml)
  "$build/bin/spacetime-tool" --results-dir "$out/$name" "$setup" > "$out/$name.log" 2>&1
  python3 - "$out/$name/summary.json" "$name" <<'PY'
import json, sys
try:
    d = json.load(open(sys.argv[1]))
    v = d.get('verification') or {}
    r = (d.get('physical_soundness') or {}).get('max_unactuated_residual')
    replay = f"{'passed' if v.get('passed') else 'FAILED'} {v.get('max_error', float('nan')):.10g}" if v else "-"
    print(f"{sys.argv[2]:30s} {d['status']:24s} {d['objective']:<24.17g} {d['iterations']:<5d} {replay:24s} "
          f"{'-' if r is None else format(r, '.10g')}")
except Exception as e:
    print(f"{sys.argv[2]:30s} no summary ({e})")
PY
done
