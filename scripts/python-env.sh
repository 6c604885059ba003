#!/usr/bin/env bash
# The Python the tests and the Dask engine of `vsdeha sweep` use: a virtual environment in .venv
# with fmpy (the FMU tests load each FMU in it) and Dask distributed (`vsdeha sweep --engine
# dask`), from the package registry, versions pinned. Run by .ci/run; safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

FMPY="fmpy==0.3.32"
DASK="dask[distributed]==2026.11.0"

if [ -x .venv/bin/python ] && .venv/bin/python -c "import fmpy, distributed" 2>/dev/null; then
  exit 0
fi
echo "== creating .venv with $FMPY and $DASK"
python3 -m venv .venv
.venv/bin/pip install --quiet --upgrade pip
.venv/bin/pip install --quiet "$FMPY" "$DASK"
