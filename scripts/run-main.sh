#!/usr/bin/env bash
# Fresh Debian machine -> dependencies, build, and the main job on the embedded default: the
# paper's comparison (`carrot evaluate`): the LMPC baseline, the RRT-LMPC expert, the NMPC
# baseline and every committed policy on the train, unseen and stress suites, 4 trials each. The tables are printed; tables,
# figures and report.html are written to out/evaluation/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/src/carrot evaluate --out out/evaluation "$@"
