#!/usr/bin/env bash
# The README's first command: install what is missing, build, and run the main job on its default
# scenario: the paper's circle (Section 3.1) beside a wall, with every solver and the SRS IK's q0: auto,
# results in results/circle_near_wall/ (replaced on a re-run). Extra arguments go to `srsplan run`
# (e.g. --solvers kdl,srs or --out DIR).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/build.sh"
"$root/build/app/srsplan" run "$root/scenarios/circle_near_wall.yaml" --out "$root/results/circle_near_wall" --force "$@"
