#!/usr/bin/env bash
# Renders a fixed set of scenes small (the built-in scene, every scene in scenes/, SPD and Cornell
# box files, Khronos glTF samples) to linear EXR and prints one "sha256  name" line per image, so
# that two commits can be compared for bit-identical output:
#   tools/image_digests.sh BUILD_DIR > before.txt   (at one commit)
#   tools/image_digests.sh BUILD_DIR > after.txt    (at another); diff before.txt after.txt
# One sample per pixel: one dispatch whatever the machine's speed, so that builds from before the
# accumulation order was fixed (samples summed in index order into the running total) compare too.
# The image bytes are hashed (tinyexr output is deterministic for the same pixels).
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
shared=${CURTAIN_SCENES_DIR:-$root/../shared/scenes}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$out}
scenes=("")
for f in "$root"/scenes/*.json "$root"/scenes/*.gltf; do scenes+=("$f"); done
for f in balls-s2 gears-s2 rings-s2 tree-s4 teapot-s2 mount-s3 sombrero-s1 jacks-s1 shells-s1 tetra-s3 lattice-s2 nurbtst; do
  [ -f "$shared/spd/$f.nff" ] && scenes+=("$shared/spd/$f.nff")
done
for f in CornellBox-Original CornellBox-Sphere CornellBox-Glossy; do
  [ -f "$shared/cornell-box/$f.obj" ] && scenes+=("$shared/cornell-box/$f.obj")
done
for m in LightsPunctualLamp BoxTextured Duck TransmissionTest; do
  for f in "$shared"/gltf/$m/glTF-Binary/*.glb "$shared"/gltf/$m/glTF/*.gltf; do
    [ -f "$f" ] && { scenes+=("$f"); break; }
  done
done
for s in "${scenes[@]}"; do
  name=${s:-builtin}
  name=$(basename "$name")
  args=(render)
  [ -n "$s" ] && args+=("$s")
  if "$build/curtain" "${args[@]}" --size 64x48 --spp 1 --seed 3 --quiet -o "$out/x.png" \
      --exr "$out/x.exr" >/dev/null 2>"$out/err"; then
    echo "$(sha256sum "$out/x.exr" | cut -c1-16)  $name"
  else
    echo "refused           $name: $(tail -n1 "$out/err")"
  fi
done
