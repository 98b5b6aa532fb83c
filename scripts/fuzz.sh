#!/usr/bin/env bash
# Fuzzes every parser (or the targets named) for SECONDS each with
# libFuzzer, under ASan + UBSan: scripts/fuzz.sh [SECONDS] [TARGET...].
# Targets: movingai_map ros_yaml map_image starts cluster_problem run_record
# replay mission_config plan_inputs team_file (fuzz/exercises.hpp says what each does). New
# inputs go to build-fuzz/corpus/TARGET, never into the checked-in seed
# corpus (fuzz/corpus/TARGET); a crash is saved under
# build-fuzz/artifacts/TARGET/ and makes the script fail. Turn each crash
# into a regression test (tests/fuzz_regressions) before fixing it.
# Targets run side by side, one a core (FUZZ_JOBS sets how many).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

seconds=${1:-60}
shift || true
targets=("$@")
if ((${#targets[@]} == 0)); then
  targets=(movingai_map ros_yaml map_image starts cluster_problem run_record replay mission_config plan_inputs team_file)
fi

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

# Fuzzes one target; its log is build-fuzz/TARGET.log, and a crash leaves
# build-fuzz/TARGET.failed.
fuzz_one() {
  local target=$1
  local corpus=build-fuzz/corpus/$target
  local artifacts=build-fuzz/artifacts/$target
  mkdir -p "$corpus" "$artifacts"
  rm -f "build-fuzz/$target.failed"
  local dict=()
  case $target in
    run_record | replay | cluster_problem) dict=(-dict=fuzz/dict/json.dict) ;;
    mission_config | ros_yaml) dict=(-dict=fuzz/dict/yaml.dict) ;;
    movingai_map) dict=(-dict=fuzz/dict/movingai_map.dict) ;;
  esac
  # Inputs up to 64 KB: the seeds are a few KB, and libFuzzer would stay
  # near their size (deep nesting and long lists need room).
  if ! "build-fuzz/fuzz/${target}_fuzzer" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -max_len=65536 "${dict[@]}" -print_final_stats=1 \
      -artifact_prefix="$artifacts/" \
      "$corpus" "fuzz/corpus/$target" >"build-fuzz/$target.log" 2>&1; then
    touch "build-fuzz/$target.failed"
  fi
}

# One fuzzer a core (FUZZ_JOBS overrides): each target still gets its
# SECONDS, in a fraction of the wall time.
jobs=${FUZZ_JOBS:-$(nproc)}
running=0
for target in "${targets[@]}"; do
  echo "fuzz: $target for ${seconds} s" >&2
  fuzz_one "$target" &
  running=$((running + 1))
  if ((running >= jobs)); then
    wait -n || true
    running=$((running - 1))
  fi
done
wait

failed=()
for target in "${targets[@]}"; do
  if [[ -e "build-fuzz/$target.failed" ]]; then
    failed+=("$target")
    tail -n 40 "build-fuzz/$target.log" >&2
  fi
  grep -E '^stat::number_of_executed_units|^#[0-9]+ *DONE' "build-fuzz/$target.log" >&2 || true
done

if ((${#failed[@]} > 0)); then
  echo "fuzz: crashes in ${failed[*]} (inputs in build-fuzz/artifacts/)" >&2
  exit 1
fi
echo "fuzz: no crash in ${targets[*]}" >&2
