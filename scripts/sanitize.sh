#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer: builds Parallax with GCC in ./build-asan (-O1 -g,
# assertions on, no -march=native; ./build is left alone) and runs the fast tests under it: the
# GoogleTest programs of build-asan/tests, less the long validation runs (TESTS below says which
# and why). The `parallax` binary that the CLI and MPI tests start is the sanitized one too.
#
# Every sanitized process writes AddressSanitizer's and LeakSanitizer's reports to
# build-asan/sanitizer-logs/asan.<pid> and ends with exit code 86 on the first report of any of
# the three. UndefinedBehaviorSanitizer's reports go to standard error whatever log_path says
# (GCC 12's libubsan beside libasan): the test programs' own are found in their output, saved in
# sanitizer-logs/<program>.out; a `parallax` started by a test fails that test through exit code
# 86. The script fails (exit 1) on a failing test or any report, and prints the reports.
# Leaks that are not Parallax's (OpenMPI's start-up and progress thread) are suppressed by
# scripts/lsan.supp, each entry with its reason. UndefinedBehaviorSanitizer instruments only the
# code compiled here (Parallax and the header-only libraries it instantiates): nothing of it is
# suppressed.
#
# Usage: scripts/sanitize.sh [--no-build] [gtest filter]   (a filter runs only those tests)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=$root/build-asan

build_it=1
if [[ ${1:-} == --no-build ]]; then
  build_it=0
  shift
fi
only=${1:-}

flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
if ((build_it)); then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
    -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DCMAKE_C_FLAGS_DEBUG="-O1 -g" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
    -DPARALLAX_NATIVE=OFF >/dev/null
  cmake --build "$build" -j2
fi

# The fast tests: program and gtest filter. Left out: runs at validation size, and tests of many
# runs under mpirun or of a long run, each 1 to 15 min under the sanitizers, whose code paths the
# kept tests run on smaller scenes (measured on 2 shared cores, 2026-12-25):
#   test_eulerian: EulerianValidation.* and EulerianTimeOrder.* (convergence studies, the
#     cavities); EulerianMpi.* (TwoRanksGiveTheMetricsOfOne: 12 runs under mpirun, 15 min;
#     ACheckpointContinuesOnAnotherRankCount: 4 min. Two ranks run in Cli.BenchRunsDistributed*,
#     a checkpoint across rank counts in LagrangianMpi.ACheckpointContinuesOnAnotherRankCount)
#   test_eulerian_bodies: the DFG cylinder scenes (*Dfg2d*); ExtremesRunOrStopCleanly (2 min)
#   test_lagrangian: the convergence studies, ten- and hundred-period runs (Gerstner.Steepness*,
#     Gerstner.NodeAlternation*, Gerstner.Hourglass*, SpectralLabels.TenPeriods*,
#     SpectralLabels.HundredPeriods*, LagrangianTimeOrder.*); LagrangianMpi.TwoRanks* (3 min);
#     SpectralLabels.GridScaleContentStaysAtTheToleranceInTheLinearLimit (1 min)
#   test_sph: SphValidation.* (Taylor-Green convergence, tank, Poiseuille, wave, dam break);
#     SphBodies.HighReynoldsNumberRunsBoundedOrStopsCleanly (a second of DFG channel flow: 3 min;
#     the channel runs in the other SphBodies tests)
# The CTest entries style.clang_format, report.quick (every scene's quick levels: as long as the
# whole CI suite) and lagrangian.linear_stability are not GoogleTest programs and are not run.
TESTS=(
  "test_core *"
  "test_validation *"
  "test_eulerian -EulerianValidation.*:EulerianTimeOrder.*:EulerianMpi.*"
  "test_eulerian_bodies -*Dfg2d*:EulerianBodies.ExtremesRunOrStopCleanly"
  "test_lagrangian -Gerstner.Steepness*:Gerstner.NodeAlternation*:Gerstner.Hourglass*:SpectralLabels.TenPeriods*:SpectralLabels.HundredPeriods*:LagrangianTimeOrder.*:LagrangianMpi.TwoRanks*:SpectralLabels.GridScaleContentStaysAtTheToleranceInTheLinearLimit"
  "test_sph -SphValidation.*:SphBodies.HighReynoldsNumberRunsBoundedOrStopsCleanly"
  "test_app *"
)

logs=$build/sanitizer-logs
rm -rf "$logs"
mkdir -p "$logs"
# halt_on_error and -fno-sanitize-recover: the first report ends the process, with exit code 86
# (not 1 or 2, which the tests expect of the command on bad input or a failed run).
# fast_unwind_on_malloc=0: the frame-pointer unwinder stops in the Debian libraries (built
# without frame pointers), and the suppressions need the whole allocation stack to tell OpenMPI's
# start-up from Parallax's own allocations (about twice the CPU time).
export ASAN_OPTIONS="log_path=$logs/asan:exitcode=86:fast_unwind_on_malloc=0:detect_leaks=1:check_initialization_order=1:strict_init_order=1:halt_on_error=1:detect_odr_violation=2"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="exitcode=86:print_stacktrace=1:halt_on_error=1"
# PETSc's own SIGSEGV handler would print its message instead of the sanitizer's stack.
export PETSC_OPTIONS="-no_signal_handler"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# The tests' scratch directories live under the temporary directory: a private one, so that a
# Release suite running at the same time does not share them.
export TMPDIR=$build/tmp
rm -rf "$TMPDIR"
mkdir -p "$TMPDIR"

failed=()
cd "$build"
for entry in "${TESTS[@]}"; do
  program=${entry%% *}
  filter=${entry#* }
  [[ -n $only ]] && filter=$only
  [[ -x tests/$program ]] || {
    echo "sanitize: tests/$program was not built" >&2
    failed+=("$program")
    continue
  }
  echo "=== $program --gtest_filter=$filter"
  start=$SECONDS
  "tests/$program" --gtest_color=no --gtest_brief=1 "--gtest_filter=$filter" \
    >"$logs/$program.out" 2>&1 || failed+=("$program")
  cat "$logs/$program.out"
  echo "=== $program: $((SECONDS - start)) s"
done

reports=0
for log in "$logs"/*; do
  [[ -e $log ]] || continue
  if grep -qE 'ERROR: (Address|Leak)Sanitizer|runtime error:|UndefinedBehaviorSanitizer' "$log"; then
    reports=$((reports + 1))
    echo "=== sanitizer report: $log"
    cat "$log"
  elif [[ $log != *.out ]]; then
    echo "=== sanitizer output without a report: $log"
    head -20 "$log"
  fi
done

echo "sanitize: ${#failed[@]} failing program(s) ${failed[*]:-}; $reports sanitizer report(s)"
((${#failed[@]} == 0 && reports == 0))
