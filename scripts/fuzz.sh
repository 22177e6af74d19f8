#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz for a set time and writes what it did.
#   scripts/fuzz.sh BUILD_DIR SECONDS_PER_TARGET PARALLEL [TARGET...]
# Each target's corpus (BUILD_DIR/fuzz/corpus/NAME) starts from its seeds and saved regressions
# and keeps what libFuzzer adds; a crash, sanitizer report, leak or hang lands in
# BUILD_DIR/fuzz/crashes/NAME/. The table goes to stdout and BUILD_DIR/fuzz/summary.csv; the exit
# status is 1 if any target found something.
set -euo pipefail
build=${1:-build-fuzz}
seconds=${2:-60}
parallel=${3:-2}
src=$(cd "$(dirname "$0")/.." && pwd)
targets=(scenario_toml sweep_toml class_toml sumo_net sumo_routes sumo_additional sumocfg cli)
[ $# -le 3 ] || targets=("${@:4}")

run_one() {
  local t=$1 corpus="$build/fuzz/corpus/$1" crashes="$build/fuzz/crashes/$1" log="$build/fuzz/$1.log"
  mkdir -p "$corpus" "$crashes"
  # seeds: the project's files of this kind (listed by CMake) and the saved regressions
  while IFS= read -r s; do
    [ -n "$s" ] || continue
    if [ -d "$s" ]; then find "$s" -type f -exec cp -n {} "$corpus/" \; ; else cp -n "$s" "$corpus/"; fi
  done < "$build/fuzz/$t.seeds"
  cp -n "$src/tests/fuzz/regressions/$t/"* "$corpus/" 2> /dev/null || true
  # the command-line target prints each run's messages: keep them out of the log
  # and one input may run the embedded arterial (seconds under the sanitizers)
  local mask=1 timeout=10 dict=()
  [ "$t" != cli ] || { mask=3; timeout=60; }
  [ ! -f "$src/tests/fuzz/dict/$t.dict" ] || dict=(-dict="$src/tests/fuzz/dict/$t.dict")
  local bin
  bin=$(find "$build" -name "fuzz_$t" -type f -perm -u+x | head -n 1)
  "$bin" "$corpus" -max_total_time="$seconds" -timeout="$timeout" "${dict[@]}" -rss_limit_mb=4096 -max_len=65536 -print_final_stats=1 \
    -close_fd_mask="$mask" -artifact_prefix="$crashes/" > "$log" 2>&1 || true
}
export -f run_one
export build seconds src

mkdir -p "$build/fuzz"
# absolute paths: the command-line target runs in its own working directory
build=$(cd "$build" && pwd)
printf '%s\n' "${targets[@]}" | xargs -P "$parallel" -I{} bash -c 'run_one {}'

found=0
summary="$build/fuzz/summary.csv"
echo "target,seconds,executions,executions_per_s,corpus_files,findings" > "$summary"
for t in "${targets[@]}"; do
  log="$build/fuzz/$t.log"
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -n 1) || true
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -n 1) || true
  corpus=$(find "$build/fuzz/corpus/$t" -type f | wc -l)
  findings=$(find "$build/fuzz/crashes/$t" -type f | wc -l)
  [ "$findings" -eq 0 ] || found=1
  if [ "${runs:-0}" -eq 0 ]; then
    echo "fuzz: $t ran no input (see $log)" >&2
    found=1
  fi
  echo "$t,$seconds,${runs:-0},${rate:-0},$corpus,$findings" >> "$summary"
done
total=$(awk -F, 'NR > 1 { s += $3 } END { print s }' "$summary")
column -s, -t < "$summary"
echo "total executions: $total"
if [ "$found" -ne 0 ]; then
  echo "fuzz: findings in $build/fuzz/crashes/ (replay one with its target binary and the file)" >&2
  exit 1
fi
