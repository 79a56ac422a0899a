#!/usr/bin/env bash
# Set up .venv if needed, then run the test suite. Extra arguments go to pytest:
#   bash test.sh            the fast suite (a few minutes on 2 cores)
#   bash test.sh -m slow    the slower end-to-end checks (CI runs both)
set -euo pipefail
cd "$(dirname "$0")"
bash setup.sh
export SDL_VIDEODRIVER=dummy
exec .venv/bin/python -m pytest "$@"
