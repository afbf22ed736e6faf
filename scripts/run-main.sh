#!/usr/bin/env bash
# Fresh Debian machine -> dependencies, build, and the main job on the embedded default:
# the goal-direct LMPC baseline and the RRT-LMPC expert on the unseen suite, 4 trials each,
# results tables on stdout, trajectories under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/src/carrot run --planner lmpc --suite unseen --trials 4 --out out/lmpc-unseen "$@"
./build/src/carrot run --planner rrt-lmpc --suite unseen --trials 4 --out out/rrt-lmpc-unseen "$@"
