#!/usr/bin/env bash
# Fresh Debian machine -> dependencies, build, and the main job on the embedded default:
# the goal-direct LMPC baseline on the unseen suite, 4 trials, results table on stdout.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/src/carrot run --planner lmpc --suite unseen --trials 4 --out out/lmpc-unseen "$@"
