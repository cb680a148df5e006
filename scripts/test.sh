#!/usr/bin/env bash
# The test command of the README (and of CI): install what is missing, build, run the whole suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
cd build
# OpenMPI refuses to run as root unless told; CI runs as root.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# ctest runs two tests at once on 2 cores, and the SPH runs take 2 OpenMP threads each: threads
# that sleep while they wait, not spin, keep the oversubscribed cores working (a 2D-1 run at D/20
# beside another: 5x faster; alone: 16 % slower, so bench does not set it).
export OMP_WAIT_POLICY=passive
ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" --timeout 1800 "$@"
