#!/usr/bin/env bash
# clang-tidy over the sources of src/ (and, through them, the headers of src/
# and include/) with the repository's .clang-tidy files (the root one, and
# src/{skills,exec,planning}/.clang-tidy with the function-size limit), using
# the compile_commands.json of a build folder. Time-boxed: files are checked
# two at a time, src/skills, src/exec, src/planning and src/sim first (in that
# order), until the time is up; the files left unchecked are named. Warnings are printed, not fatal; the
# exit code is 1 only for errors (clang-tidy could not compile a file, or a
# check is an error), 0 otherwise.
# Usage: scripts/run-clang-tidy.sh [BUILD_DIR]   (default: build)
# Environment: FOON_TIDY_SECONDS (time box, default 600), FOON_TIDY_JOBS (2),
#   CLANG_TIDY (default: clang-tidy-14, else clang-tidy).
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"
build="$(cd "${1:-build}" && pwd)"
seconds="${FOON_TIDY_SECONDS:-600}"
jobs="${FOON_TIDY_JOBS:-2}"
clang_tidy="${CLANG_TIDY:-}"
if [[ -z "$clang_tidy" ]]; then
  for c in clang-tidy-14 clang-tidy; do
    if command -v "$c" >/dev/null; then clang_tidy="$c"; break; fi
  done
fi
[[ -n "$clang_tidy" ]] || { echo "run-clang-tidy: clang-tidy not found (apt-get install clang-tidy)" >&2; exit 2; }
[[ -f "$build/compile_commands.json" ]] ||
  { echo "run-clang-tidy: no $build/compile_commands.json (configure the build first)" >&2; exit 2; }

# The compile commands without the ccache launcher, and with -Werror left out:
# compiler warnings are reported as warnings here too.
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python3 - "$build/compile_commands.json" "$work/compile_commands.json" "$root" "$work/files" <<'PY'
import json, shlex, sys
src, dst, root, files_out = sys.argv[1:5]
entries = json.load(open(src))
kept, files = [], []
for e in entries:
    args = e.get("arguments") or shlex.split(e["command"])
    while args and args[0].endswith("ccache"):
        args = args[1:]
    args = [a for a in args if a != "-Werror"]
    e.pop("command", None)
    e["arguments"] = args
    kept.append(e)
    f = e["file"]
    if f.startswith(root + "/src/") and f.endswith(".cpp") and f not in files:
        files.append(f)
json.dump(kept, open(dst, "w"))
first = ("/src/skills/", "/src/exec/", "/src/planning/", "/src/sim/")
files.sort(key=lambda f: (next((i for i, p in enumerate(first) if p in f), len(first)), f))
open(files_out, "w").write("\n".join(files) + "\n")
PY
mapfile -t files <"$work/files"
echo "run-clang-tidy: $("$clang_tidy" --version | grep -i version | head -1), ${#files[@]} files, ${seconds} s"

deadline=$((SECONDS + seconds))
header_filter="^${root}/(src|include)/"
: >"$work/failed"
: >"$work/done"
check() {  # one file; its output in one piece
  local f="$1" out rc
  out="$(timeout "$(( deadline - SECONDS > 0 ? deadline - SECONDS : 1 ))" \
    "$clang_tidy" -p "$work" --quiet --header-filter="$header_filter" "$f" 2>&1)" && rc=0 || rc=$?
  if [[ $rc -eq 124 ]]; then
    return 0  # time is up: counted as unchecked below
  fi
  echo "$f" >>"$work/done"
  if [[ -n "$out" ]]; then printf '%s\n' "$out" | grep -v -E '^[0-9]+ warnings? generated\.$' || true; fi
  if [[ $rc -ne 0 ]]; then echo "$f" >>"$work/failed"; fi
}
running=0
for f in "${files[@]}"; do
  ((SECONDS < deadline)) || break
  check "$f" &
  running=$((running + 1))
  if ((running >= jobs)); then wait -n || true; running=$((running - 1)); fi
done
wait
checked=$(wc -l <"$work/done")
if ((checked < ${#files[@]})); then
  echo "run-clang-tidy: time box of ${seconds} s reached: $((${#files[@]} - checked)) of ${#files[@]} files unchecked:"
  grep -vxF -f "$work/done" "$work/files" | sed 's/^/  /' || true
fi
if [[ -s "$work/failed" ]]; then
  echo "run-clang-tidy: errors in:" >&2
  sed 's/^/  /' "$work/failed" >&2
  exit 1
fi
echo "run-clang-tidy: ${checked} files checked, no errors"
