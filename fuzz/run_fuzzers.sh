#!/usr/bin/env bash
# Runs every libFuzzer target of fuzz/ for a fixed time and fails on any finding.
#
#   fuzz/run_fuzzers.sh BUILD_DIR [SECONDS_PER_TARGET] [TARGET...]
#
# BUILD_DIR holds the built targets in bin/ (see fuzz/CMakeLists.txt);
# SECONDS_PER_TARGET defaults to 60; TARGETs are the short names
# (pddl_parser foon_reader sas_plan scene_loader; default: all four).
# Each target starts from its seed corpus fuzz/corpus/<corpus> plus what
# earlier runs added in BUILD_DIR/corpus-<corpus>, with its dictionary, a
# 10 s time-out per input and a 2 GB memory limit. A finding (crash, failed
# check, exception other than the documented foon::Error, sanitizer report,
# leak, time-out, out of memory) is written to BUILD_DIR/findings/ and the
# script exits 1 after running the rest. Exit 2: a target is not built.
set -uo pipefail

if (($# < 1)); then
  echo "usage: $0 BUILD_DIR [SECONDS_PER_TARGET] [TARGET...]" >&2
  exit 2
fi
fuzz_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build_dir="$(cd "$1" && pwd)" || exit 2
seconds="${2:-60}"
shift $(($# >= 2 ? 2 : 1))
targets=("$@")
((${#targets[@]})) || targets=(pddl_parser foon_reader sas_plan scene_loader)

corpus_of() {
  case "$1" in
    pddl_parser) echo pddl ;;
    foon_reader) echo foon ;;
    sas_plan) echo sas_plan ;;
    scene_loader) echo scene ;;
    *) return 1 ;;
  esac
}

mkdir -p "$build_dir/findings"
failed=()
for t in "${targets[@]}"; do
  corpus="$(corpus_of "$t")" || { echo "run_fuzzers: unknown target '$t'" >&2; exit 2; }
  exe="$build_dir/bin/foon_${t}_fuzz"
  [[ -x "$exe" ]] || { echo "run_fuzzers: $exe is not built" >&2; exit 2; }
  work="$build_dir/corpus-$corpus"
  mkdir -p "$work"
  log="$build_dir/findings/$t.log"
  echo "run_fuzzers: $t for ${seconds}s (log: $log)"
  "$exe" -dict="$fuzz_dir/$corpus.dict" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=8192 -print_final_stats=1 -artifact_prefix="$build_dir/findings/$t-" \
    "$work" "$fuzz_dir/corpus/$corpus" >"$log" 2>&1
  rc=$?
  if ((rc != 0)); then
    echo "run_fuzzers: $t FOUND A PROBLEM (exit $rc); input in $build_dir/findings/$t-*:" >&2
    grep -E "ERROR|what\(\)|Test unit written|SUMMARY" "$log" | head -20 >&2
    failed+=("$t")
  else
    grep -E "^Done|stat::number_of_executed_units" "$log" | sed "s/^/run_fuzzers: $t: /"
  fi
done
if ((${#failed[@]})); then
  echo "run_fuzzers: findings in: ${failed[*]}" >&2
  exit 1
fi
echo "run_fuzzers: no findings"
