#!/usr/bin/env bash
# Create (or reuse) the virtual environment .venv and install traffic_dqn into it, with the exact
# versions of constraints.txt. Torch goes first, pinned: a bare `torch` requirement would pull the
# newest multi-GB CUDA build. Re-running is instant while constraints.txt and pyproject.toml are
# unchanged.
set -euo pipefail
cd "$(dirname "$0")"
venv=${TRAFFIC_DQN_VENV:-.venv}
python=$(command -v python3.11 || command -v python3)
stamp="$venv/.traffic_dqn-setup"
wanted=$(cat constraints.txt pyproject.toml | sha256sum | cut -d' ' -f1)
if [[ -f $stamp && $(cat "$stamp") == "$wanted" && -x $venv/bin/traffic-dqn ]]; then
    exit 0
fi
echo "setup: installing traffic_dqn into $venv (first time: a few minutes)" >&2
# torch 2.14.1 is a CUDA build (the CPU build of that release is not on PyPI): the venv takes
# about 7.2 GB. Say so before pip fills the disk halfway (a venv that has torch needs little more).
need_kb=$((8 * 1024 * 1024))
free_kb=$(df -Pk "$(dirname "$(realpath -m "$venv")")" | awk 'NR == 2 {print $4}')
if ! compgen -G "$venv/lib/python3*/site-packages/torch" >/dev/null && (( free_kb < need_kb )); then
    echo "setup: $venv needs about 8 GB free, $((free_kb / 1024)) MB is: free some disk," \
        "or set TRAFFIC_DQN_VENV to a folder on a larger one" >&2
    exit 2
fi
[[ -x $venv/bin/python ]] || "$python" -m venv "$venv"
"$venv/bin/python" -m pip install -q --disable-pip-version-check "$(grep '^torch==' constraints.txt)"
"$venv/bin/python" -m pip install -q --disable-pip-version-check -c constraints.txt -e ".[dev,highway,video,ray,multiagent,tensorboard,peers]"
echo "$wanted" > "$stamp"
