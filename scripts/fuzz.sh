#!/usr/bin/env bash
# libFuzzer campaigns on the input readers (issue 25): configures and builds fuzz/ with clang in
# ./build-fuzz (-fsanitize=fuzzer,address,undefined; ./build is left alone), then runs each target
# for N seconds, one after the other, from its seed corpus:
#   fuzz_scene       the scene reader with --set overrides: fuzz/corpus/scene + validation/cases
#   fuzz_checkpoint  the checkpoint reader: fuzz/corpus/checkpoint (real checkpoints)
#   fuzz_table       the reference-table reader: fuzz/corpus/table + validation/reference
# Inputs the fuzzer finds go to build-fuzz/corpus/<target> (kept between runs, so a campaign goes
# on where the last one stopped); a crash, leak, timeout or out-of-memory input is saved as
# build-fuzz/artifacts/<target>/<kind>-<hash>. Exits 1 when any target found one; prints the
# executions per target either way.
#
# Usage: scripts/fuzz.sh [--seconds N] [--no-build] [target ...]   (default: 600 s, all three)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=$root/build-fuzz

seconds=600
build_it=1
targets=()
while (($#)); do
  case $1 in
    --seconds) seconds=$2; shift 2 ;;
    --no-build) build_it=0; shift ;;
    fuzz_scene | fuzz_checkpoint | fuzz_table) targets+=("$1"); shift ;;
    *) echo "usage: scripts/fuzz.sh [--seconds N] [--no-build] [fuzz_scene|fuzz_checkpoint|fuzz_table ...]" >&2
       exit 64 ;;
  esac
done
((${#targets[@]})) || targets=(fuzz_scene fuzz_checkpoint fuzz_table)

if ((build_it)); then
  generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  [[ -f $build/CMakeCache.txt ]] && generator=()  # keep the generator it was configured with
  cmake -S fuzz -B "$build" "${generator[@]}" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    >/dev/null
  cmake --build "$build" -j2 --target "${targets[@]}"
fi

declare -A seeds=(
  [fuzz_scene]="fuzz/corpus/scene validation/cases"
  [fuzz_checkpoint]="fuzz/corpus/checkpoint"
  [fuzz_table]="fuzz/corpus/table validation/reference"
)

# One process, one core: the machines are shared. OpenMPI's singleton start (fuzz_checkpoint)
# is what `parallax run` does without mpirun.
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Leaks are findings: libFuzzer checks after every input that allocated more than it freed.
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

failed=0
summary=()
for t in "${targets[@]}"; do
  corpus=$build/corpus/$t artifacts=$build/artifacts/$t
  mkdir -p "$corpus" "$artifacts"
  log=$build/$t.log
  read -r -a dirs <<<"${seeds[$t]}"
  echo "fuzz: $t for $seconds s (log: $log)"
  stamp=$build/$t.started
  touch "$stamp"
  status=0
  # -timeout: one input taking 10 s is a hang; -rss_limit_mb: a reader asking for gigabytes is
  # a finding (a size taken from the file unchecked).
  "$build/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$corpus" "${dirs[@]}" >"$log" 2>&1 || status=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  found=$(find "$artifacts" -type f -newer "$stamp" | wc -l)  # this run's, not earlier ones
  if ((status != 0)); then
    failed=1
    echo "fuzz: $t FAILED (exit $status); the end of its log:"
    grep -E "^(==[0-9]+==ERROR|SUMMARY|.*runtime error|fuzz_[a-z]+: )" "$log" | head -20 || true
    tail -5 "$log"
  fi
  summary+=("$(printf '%-16s %12s executions in %s s, %s corpus inputs, %s new artifacts, %s' "$t" \
    "${execs:-?}" "$seconds" "$(ls "$corpus" | wc -l)" "$found" \
    "$( ((status == 0)) && echo ok || echo "FAILED (exit $status)")")")
done
printf 'fuzz: %s\n' "${summary[@]}"
exit $failed
