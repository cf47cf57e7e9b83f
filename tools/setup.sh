#!/usr/bin/env bash
# Curtain set-up on Debian 12: installs the Debian packages it needs (apt-get, as root or through
# sudo), configures with CMake and builds. Safe to run again: it installs only what is missing.
#   tools/setup.sh [build-dir]        (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${1:-build}

PACKAGES=(
  cmake ninja-build g++ pkg-config git
  mesa-vulkan-drivers libvulkan-dev vulkan-validationlayers vulkan-tools
  glslang-tools spirv-tools
  libglm-dev libtinygltf-dev libstb-dev nlohmann-json3-dev libtinyexr-dev libtinyobjloader-dev
  googletest libgtest-dev libglfw3-dev libembree-dev
  xvfb xauth python3-venv
  clang libfuzzer-14-dev
  munge slurmctld slurmd slurm-client  # the slurm test's local cluster (tools/slurm/local_cluster.sh)
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# CI always has ../shared/scenes: there a missing scene is a failure, not a skip (design.md §2).
# tools/quickstart.sh test (what .ci/run runs) asks for it through CURTAIN_REQUIRE_SCENES=ON.
REQUIRE_SCENES=${CURTAIN_REQUIRE_SCENES:-OFF}
if [ "${CI:-}" = "true" ]; then REQUIRE_SCENES=ON; fi
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCURTAIN_REQUIRE_SCENES=$REQUIRE_SCENES
cmake --build "$BUILD_DIR" -j"$(nproc)"
