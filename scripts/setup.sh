# Shared set-up for scripts/run and scripts/test: sourced, not run.
# Installs the Debian 12 packages that are missing, then configures and builds into build/.

TIPOVER_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TIPOVER_BUILD_DIR="${TIPOVER_BUILD_DIR:-$TIPOVER_ROOT/build}"

# Everything the project needs, by Debian package name. zlib1g-dev: assimp's CMake package
# links libz.so, which libassimp-dev does not pull in. clang-14 and libclang-rt-14-dev:
# libFuzzer and clang's sanitizer runtimes (scripts/fuzz).
TIPOVER_PACKAGES=(
  g++ make cmake pkg-config
  libeigen3-dev liburdfdom-dev libassimp-dev zlib1g-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev qt6-svg-dev qt6-qpa-plugins
  libgl-dev libosmesa6-dev xvfb xauth poppler-utils
  clang-14 libclang-rt-14-dev
)

# tipover_install_missing_packages [PACKAGE...]: the project's packages (or the ones named)
# that are not installed yet.
tipover_install_missing_packages() {
  local missing=() pkg wanted=("$@")
  [ ${#wanted[@]} -eq 0 ] && wanted=("${TIPOVER_PACKAGES[@]}")
  for pkg in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return 0

  echo "Installing missing Debian packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "error: need root or sudo to install: ${missing[*]}" >&2; return 1; }
    sudo=(sudo)
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# TIPOVER_CMAKE_ARGS: extra configure arguments (CI sets -DTIPOVER_WERROR=ON).
# TIPOVER_BUILD_NICE: a command the build runs under ("nice -n 10" for the long sanitized and
# fuzzing builds, so that others' builds go first). TIPOVER_BUILD_TARGETS: what to build
# (default: everything).
tipover_build() {
  # shellcheck disable=SC2086
  cmake -S "$TIPOVER_ROOT" -B "$TIPOVER_BUILD_DIR" -DCMAKE_BUILD_TYPE=Release ${TIPOVER_CMAKE_ARGS:-}
  local targets=()
  [ -n "${TIPOVER_BUILD_TARGETS:-}" ] && read -r -a targets <<<"--target $TIPOVER_BUILD_TARGETS"
  # shellcheck disable=SC2086
  ${TIPOVER_BUILD_NICE:-} cmake --build "$TIPOVER_BUILD_DIR" -j "$(nproc 2>/dev/null || echo 2)" "${targets[@]}"
}
