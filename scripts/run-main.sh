#!/usr/bin/env bash
# Fresh Debian machine -> dependencies, build, and the main job on the embedded default:
# the goal-direct LMPC baseline, the RRT-LMPC expert and the committed SAC+demo policy on the
# unseen suite, 4 trials each, results tables on stdout, trajectories under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/src/carrot run --planner lmpc --suite unseen --trials 4 --out out/lmpc-unseen "$@"
./build/src/carrot run --planner rrt-lmpc --suite unseen --trials 4 --out out/rrt-lmpc-unseen "$@"
./build/src/carrot run --planner policy --policy policies/sac-demo/policy.pt --suite unseen --trials 4 --out out/sac-demo-unseen "$@"
