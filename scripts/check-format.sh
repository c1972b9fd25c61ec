#!/usr/bin/env bash
# Checks that the C++ sources are formatted with the repository's .clang-format:
# clang-format --dry-run -Werror over the tracked *.cpp, *.hpp and *.h files of
# src include apps test fuzz bench. Prints each difference; exit code 1 when
# any file is not formatted, 0 when all are. To format them:
#   git ls-files -- src include apps test fuzz bench | grep -E '\.(cpp|hpp|h)$' | xargs clang-format -i
# Environment: CLANG_FORMAT (default: clang-format-14, else clang-format).
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format="${CLANG_FORMAT:-}"
if [[ -z "$clang_format" ]]; then
  for c in clang-format-14 clang-format; do
    if command -v "$c" >/dev/null; then clang_format="$c"; break; fi
  done
fi
[[ -n "$clang_format" ]] || { echo "check-format: clang-format not found (apt-get install clang-format)" >&2; exit 2; }
[[ -f .clang-format ]] || { echo "check-format: no .clang-format in $(pwd)" >&2; exit 2; }
mapfile -t files < <(git ls-files -- src include apps test fuzz bench | grep -E '\.(cpp|hpp|h)$')
echo "check-format: $("$clang_format" --version | head -1), ${#files[@]} files"
unformatted=()
for f in "${files[@]}"; do
  "$clang_format" --style=file --dry-run -Werror "$f" || unformatted+=("$f")
done
if ((${#unformatted[@]})); then
  echo "check-format: ${#unformatted[@]} of ${#files[@]} files are not formatted:" >&2
  printf '  %s\n' "${unformatted[@]}" >&2
  exit 1
fi
echo "check-format: all ${#files[@]} files formatted"
