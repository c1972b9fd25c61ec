#!/usr/bin/env bash
# Checks that libfoon configures, builds and passes its Bullet-free tests with
# the simulation switched off (-DFOON_WITH_BULLET=OFF), even on this machine
# where Bullet is installed:
#   1. configure into BUILD_DIR (default build-nobullet/): Bullet is not looked
#      for (no BULLET_* entry in the cache);
#   2. build everything that configuration has: foon::foon, `foon`,
#      `foon_exec` (--symbolic only) and the Bullet-free tests;
#   3. nothing compiled or linked touches Bullet: no translation unit of
#      src/sim/, no Bullet include directory in compile_commands.json, no
#      Bullet header among the headers the compiler read (ninja's deps), no
#      Bullet library linked into or Bullet symbol defined in foon_exec;
#   4. foon_exec refuses the Bullet modes with exit code 2 and a message;
#   5. the tests of that configuration pass (ctest, -j2; the consumer test
#      installs the tree and builds a find_package(foon) project against it).
# Usage: scripts/check-no-bullet.sh [BUILD_DIR]
# Environment: FOON_WARNINGS_AS_ERRORS (default ON), CCACHE_* as for the main build.
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${1:-build-nobullet}"
fail() { echo "check-no-bullet: $*" >&2; exit 1; }

configure=(-DFOON_WITH_BULLET=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
           "-DFOON_WARNINGS_AS_ERRORS=${FOON_WARNINGS_AS_ERRORS:-ON}")
[[ -f "$dir/CMakeCache.txt" ]] || configure+=(-G Ninja)
command -v ccache >/dev/null && configure+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$dir" "${configure[@]}" >/dev/null

# 1. Bullet not even looked for.
if grep -E '^(BULLET_|pkgcfg_lib_BULLET_)' "$dir/CMakeCache.txt"; then
  fail "FOON_WITH_BULLET=OFF still looked Bullet up (the CMake cache entries above)"
fi

# 2. Everything of this configuration (it holds only what is Bullet-free).
cmake --build "$dir" -j2

# 3. Nothing Bullet compiled, included or linked.
[[ -f "$dir/compile_commands.json" ]] || fail "$dir/compile_commands.json missing"
if grep -E '"file": *"[^"]*/src/sim/' "$dir/compile_commands.json"; then
  fail "sources of src/sim/ are compiled without Bullet"
fi
if grep -E '(-I|-isystem )[^ "]*/bullet[/ "]' "$dir/compile_commands.json"; then
  fail "a compile command has a Bullet include directory"
fi
bullet_headers="$(ninja -C "$dir" -t deps | grep -iE '/bullet/|/bt[A-Z][A-Za-z]*\.h$' | sort -u || true)"
[[ -z "$bullet_headers" ]] || fail "translation units read Bullet headers:"$'\n'"$bullet_headers"
exec_bin="$dir/bin/foon_exec"
[[ -x "$exec_bin" ]] || fail "$exec_bin was not built"
if ldd "$exec_bin" | grep -i bullet; then fail "foon_exec is linked with a Bullet library"; fi
if nm -C --defined-only "$exec_bin" | grep -E ' (bt[A-Z][A-Za-z]+::|foon::sim::Bullet)' | head -5 | grep .; then
  fail "foon_exec defines Bullet symbols"
fi

# 4. The Bullet modes: a clear error, exit code 2.
for mode in "--recipe greek_salad" "--scene data/scenes/greek_salad.yaml --perceive"; do
  set +e
  # shellcheck disable=SC2086
  err="$("$exec_bin" $mode 2>&1 >/dev/null)"
  rc=$?
  set -e
  [[ $rc -eq 2 ]] || fail "foon_exec $mode: exit code $rc, expected 2 (built without Bullet)"
  grep -q 'without Bullet' <<<"$err" || fail "foon_exec $mode: the error does not say Bullet is missing: $err"
done

# 5. The tests of this configuration.
ctest --test-dir "$dir" -j2 --output-on-failure
echo "check-no-bullet: FOON_WITH_BULLET=OFF configures, builds and passes its tests, with nothing of Bullet"
