#!/usr/bin/env bash
# Set up .venv if needed, then the main job: train task1_fast, the recipe that passes the built-in
# empty map (task1) in the least training wall time, and write runs/task1_fast*/ with
# reward_curve.png, drive.png and brain.pt.
# Extra arguments go to `traffic-dqn train`, e.g.  bash run.sh --set env.map=task3
set -euo pipefail
cd "$(dirname "$0")"
bash setup.sh
export SDL_VIDEODRIVER=${SDL_VIDEODRIVER:-dummy}
exec .venv/bin/traffic-dqn train task1_fast "$@"
