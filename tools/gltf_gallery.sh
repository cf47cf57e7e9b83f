#!/usr/bin/env bash
# The glTF contact sheet of the README: every model in ../shared/scenes/gltf rendered with default
# settings by build/curtain into docs/gallery/gltf_samples.png, with its index
# docs/gallery/gltf_samples.md (verdicts and warnings per model).
#   tools/gltf_gallery.sh [BUILD_DIR] [extra gltf_gallery.py options, e.g. --size 96x72 --check]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
shift || true
shared=${CURTAIN_SCENES_DIR:-$root/../shared/scenes}
mkdir -p "$root/docs/gallery"
exec python3 "$root/tools/gltf_gallery.py" "$build/curtain" "$shared/gltf" \
  "$root/docs/gallery/gltf_samples.png" "$@"
