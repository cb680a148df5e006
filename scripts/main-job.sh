#!/usr/bin/env bash
# The main job of the README: install what is missing, build, and run the side-by-side benchmark on
# two scenes that every solver runs: Gerstner's deep-water wave (exact, labels, SPH) and the
# Taylor-Green vortex (exact, Eulerian, SPH, and labels up to their expected stop at t = 0.36 s),
# every level, three times each: 70 s on 2 idle cores after the build (measured), exit 0.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
exec build/app/parallax bench validation/cases/gerstner-deep-compare.yaml \
  validation/cases/taylor-green-2d.yaml --repeat 3 --out bench "$@"
