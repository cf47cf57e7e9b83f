#!/bin/bash
# The prepared device run on a real GPU: build what the benchmark needs if it is not
# built, then run bench_trace and a headless render on the machine's preferred Vulkan device (a
# discrete GPU ranks before an integrated one, before lavapipe: host/vk/context.cpp) and leave
# their output in OUT_DIR (default: $OUT if set, else ./bench-gpu).
#
#   tools/bench_gpu.sh [OUT_DIR] [--size WxH] [--build-dir DIR] [--device NAME|INDEX]
#
# It installs nothing (a lent device machine has no network): when a tool or library is missing
# it says which and stops. Everything it prints also goes to OUT_DIR/bench_gpu.log.
set -euo pipefail
cd "$(dirname "$0")/.."

out="${OUT:-bench-gpu}"
size=1920x1080
build=build-gpu
device=()
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size="$2"; shift 2 ;;
    --build-dir) build="$2"; shift 2 ;;
    --device) device=(--device "$2"); shift 2 ;;
    -*) echo "bench_gpu.sh: unknown option $1" >&2; exit 2 ;;
    *) out="$1"; shift ;;
  esac
done
if ! [[ "$size" =~ ^[0-9]+x[0-9]+$ ]]; then
  echo "bench_gpu.sh: --size expects WxH, got '$size'" >&2
  exit 2
fi
mkdir -p "$out"
exec > >(tee "$out/bench_gpu.log") 2>&1

echo "bench_gpu.sh: $(date -u +%FT%TZ) on $(hostname), commit $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
command -v nvidia-smi > /dev/null && nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv || true

if [ ! -x "$build/tools/bench_trace" ] || [ ! -x "$build/curtain" ]; then
  missing=()
  for tool in cmake glslangValidator spirv-val c++; do
    command -v "$tool" > /dev/null || missing+=("$tool")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "bench_gpu.sh: cannot build: missing ${missing[*]} (tools/setup.sh installs them on Debian 12)" >&2
    exit 1
  fi
  generator=()
  command -v ninja > /dev/null && generator=(-G Ninja)
  cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release > "$out/cmake.log" 2>&1 ||
    { echo "bench_gpu.sh: cmake failed (libraries missing?); see $out/cmake.log" >&2; tail -20 "$out/cmake.log" >&2; exit 1; }
  cmake --build "$build" --target bench_trace curtain -j "$(nproc)" > "$out/build.log" 2>&1 ||
    { echo "bench_gpu.sh: build failed; see $out/build.log" >&2; tail -20 "$out/build.log" >&2; exit 1; }
fi

echo "== ray batches against Embree ($size; Curtain on the Vulkan device, Embree on $(nproc) threads)"
"$build/tools/bench_trace" --size "$size" --threads "$(nproc)" "${device[@]}" --out "$out/bench_trace"

echo "== renderer: built-in scene and the SPD sphereflake (balls-s4), $size, 16 samples per pixel"
for scene in "" ../shared/scenes/spd/balls-s4.nff; do
  name=$(basename "${scene:-builtin}" .nff)
  "$build/curtain" render $scene --size "$size" --spp 16 "${device[@]}" -o "$out/render_$name.png" \
    --stats "$out/render_$name.json"
done
if grep -q "device llvmpipe" "$out/bench_gpu.log"; then
  echo "bench_gpu.sh: note: the device was lavapipe (no GPU driver found): these are CPU figures"
fi
echo "bench_gpu.sh: results in $out"
