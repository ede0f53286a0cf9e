#!/usr/bin/env bash
# Installs the peer, PySPH 1.0b2, from the package registry into a virtual environment under
# target/pysph-venv, for `ebweld bench --vs-pysph`. Idempotent: does nothing when it is there.
set -euo pipefail
cd "$(dirname "$0")/.."
VENV="$PWD/target/pysph-venv"
if [ -x "$VENV/bin/pysph" ] && "$VENV/bin/python" -c "import pysph" 2>/dev/null; then
    exit 0
fi
command -v python3 >/dev/null 2>&1 || { echo "pysph_env: needs python3 (Debian: python3 python3-venv python3-dev)" >&2; exit 1; }
echo "pysph_env: installing PySPH 1.0b2 into $VENV (compiles Cython extensions: several minutes)" >&2
python3 -m venv "$VENV" || { echo "pysph_env: python3 -m venv failed (Debian: python3-venv)" >&2; exit 1; }
"$VENV/bin/pip" install -q numpy 'cython<3.1' setuptools wheel mako cyarray compyle
"$VENV/bin/pip" install -q --no-build-isolation pysph==1.0b2
"$VENV/bin/python" -c "import pysph; print('pysph_env: PySPH', pysph.__version__, 'in', '$VENV')" >&2
