#!/usr/bin/env bash
# Creates the Python virtual environment the optional cross-checks run in (Tests/CrossCheck/*.py):
# OpenSim 4.6, Pinocchio and example-robot-data, pinned, from PyPI.
#
#   Tests/CrossCheck/setup_venv.sh [VENV]      default VENV: build/crosscheck-venv
#
# CMake registers the cross-check ctests (label `crosscheck`) only when VENV/bin/python exists at
# configure time (SPACETIME_CROSSCHECK_VENV, default <build>/crosscheck-venv), so run this before
# configuring (`./setup.sh test` does both). Idempotent: a venv that already has all three
# packages at the pinned versions is left alone. A failed install removes the half-made venv, so
# a broken venv never turns the cross-checks on.
#
# Python: $SPACETIME_PYTHON, else Debian's /usr/bin/python3 (needs python3-venv), else python3.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
VENV=${1:-$ROOT/build/crosscheck-venv}
# Pinned so the stored reference values stay reproducible (regenerate them when changing these).
REQUIREMENTS=(opensim==4.6 pin==4.1.0 example-robot-data==6.0.0)

if [ -n "${SPACETIME_PYTHON:-}" ]; then PYTHON=$SPACETIME_PYTHON
elif [ -x /usr/bin/python3 ]; then PYTHON=/usr/bin/python3
else PYTHON=python3; fi

check() {
  "$VENV/bin/python" - "$@" <<'EOF' 2>/dev/null
import os, sys
from importlib.metadata import distribution, version
wanted = dict(r.split("==") for r in sys.argv[1:])
import opensim, pinocchio  # noqa: F401  (they must import, not just be installed)
# example-robot-data 6 ships its robots as data only (no Python module).
robots = distribution("example-robot-data").locate_file("cmeel.prefix/share/example-robot-data/robots")
ok = os.path.isdir(str(robots)) and all(version(p) == v for p, v in wanted.items())
sys.exit(0 if ok else 1)
EOF
}

if [ -x "$VENV/bin/python" ] && check "${REQUIREMENTS[@]}"; then
  echo "crosscheck venv: $VENV is up to date (${REQUIREMENTS[*]})"
  exit 0
fi

start=$(date +%s)
echo "crosscheck venv: creating $VENV with $PYTHON; installing ${REQUIREMENTS[*]} from PyPI"
rm -rf "$VENV"
mkdir -p "$(dirname "$VENV")"
trap 'echo "crosscheck venv: FAILED; removing $VENV" >&2; rm -rf "$VENV"' ERR
"$PYTHON" -m venv "$VENV"
"$VENV/bin/python" -m pip install --disable-pip-version-check --no-input -q "${REQUIREMENTS[@]}"
check "${REQUIREMENTS[@]}" || { echo "crosscheck venv: the installed packages do not import" >&2; false; }
trap - ERR
echo "crosscheck venv: ready in $(( $(date +%s) - start )) s ($("$VENV/bin/python" -m pip freeze --disable-pip-version-check | grep -iE '^(opensim|pin|example-robot-data)==' | tr '\n' ' '))"
