#!/usr/bin/env bash
# One-stop set-up for a fresh Debian 12 machine (run as root, from anywhere):
#   1. installs the Debian packages libfoon needs (skipped when all are present),
#   2. installs Fast Downward (PyPI up-fast-downward==1.0.0) into the ignored
#      folder third_party/fast-downward/venv (skipped when present),
#   3. configures and builds into build/ (incremental on a second run).
# Environment: FOON_BUILD_DIR (default build), FOON_BUILD_TYPE (RelWithDebInfo),
# FOON_WARNINGS_AS_ERRORS (OFF; CI sets ON), FOON_JOBS (nproc),
# FOON_CCACHE (ON: compile through ccache when it is installed; the cache lives
# outside the clone, in CCACHE_DIR or ~/.cache/ccache, so it survives between
# clones on one machine).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${FOON_BUILD_DIR:-$root/build}"
build_type="${FOON_BUILD_TYPE:-RelWithDebInfo}"
werror="${FOON_WARNINGS_AS_ERRORS:-OFF}"
jobs="${FOON_JOBS:-$(nproc)}"

packages=(
  build-essential cmake ninja-build pkg-config git ccache
  libeigen3-dev libbullet-dev liburdfdom-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev libcairo2-dev libompl-dev
  python3 python3-venv python3-pip graphviz
  colcon python3-colcon-cmake python3-colcon-ros python3-colcon-test-result
  python3-colcon-package-selection python3-colcon-parallel-executor
  python3-colcon-output python3-colcon-defaults python3-colcon-library-path
  python3-colcon-metadata python3-colcon-recursive-crawl python3-colcon-bash
  python3-colcon-package-information python3-colcon-pkg-config
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

fd_root="$root/third_party/fast-downward"
fd_venv="$fd_root/venv"
fd_stamp="$fd_root/.installed-up-fast-downward-1.0.0"
if [[ ! -f "$fd_stamp" ]]; then
  echo "setup: installing Fast Downward (up-fast-downward==1.0.0) into $fd_venv"
  rm -rf "$fd_venv"
  mkdir -p "$fd_root"
  /usr/bin/python3 -m venv "$fd_venv"
  "$fd_venv/bin/pip" install --quiet --disable-pip-version-check "up-fast-downward==1.0.0"
  driver=$(ls "$fd_venv"/lib/python3*/site-packages/up_fast_downward/downward/fast-downward.py)
  "$fd_venv/bin/python" "$driver" --version >/dev/null 2>&1 || true
  touch "$fd_stamp"
fi

launcher=()
if [[ "${FOON_CCACHE:-ON}" == "ON" ]] && command -v ccache >/dev/null; then
  # Hits across clones in different folders: paths relative to the clone.
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$root")}"
  export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
generator=()
[[ -f "$build_dir/CMakeCache.txt" ]] || generator=(-G Ninja)
cmake -S "$root" -B "$build_dir" "${generator[@]}" "${launcher[@]}" \
  -DCMAKE_BUILD_TYPE="$build_type" -DFOON_WARNINGS_AS_ERRORS="$werror" >/dev/null
cmake --build "$build_dir" -j "$jobs"
