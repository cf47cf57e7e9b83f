#!/usr/bin/env bash
# Container entry of the Kubernetes render (render-job.yaml, merge-job.yaml):
#   entry.sh render    one index of an Indexed Job: samples task_range(SPP, TASKS, JOB_COMPLETION_INDEX)
#                      into $OUTDIR/parts/part_IIIII.exr (the same mapping and names as Slurm's)
#   entry.sh merge     all TASKS partials into $OUTDIR/image.png and image.exr (tools/slurm/merge.sbatch)
# Environment: SCENE (a file, or "builtin"), SPP, TASKS (the Job's completions), OUTDIR (a volume
# every pod mounts), RENDER_OPTIONS (extra render options, split on spaces), CURTAIN_BIN (default
# curtain on PATH). JOB_COMPLETION_INDEX is set by Kubernetes for completionMode: Indexed.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
slurm_tools=$here/../slurm
. "$slurm_tools/task_range.sh"
curtain=${CURTAIN_BIN:-curtain}
: "${SPP:?SPP must be set}" "${TASKS:?TASKS must be set}" "${OUTDIR:?OUTDIR must be set}"
read -r -a options <<<"${RENDER_OPTIONS:-}"

case "${1:-}" in
  render)
    index=${JOB_COMPLETION_INDEX:?JOB_COMPLETION_INDEX is not set (not an Indexed Job?)}
    range=$(task_range "$SPP" "$TASKS" "$index")
    scene_arg=()
    if [ "${SCENE:-builtin}" != builtin ]; then scene_arg=("$SCENE"); fi
    mkdir -p "$OUTDIR/parts"
    part=$(printf '%s/parts/part_%05d.exr' "$OUTDIR" "$index")
    echo "index $index of $TASKS: samples $range of $SPP -> $part"
    exec "$curtain" render "${scene_arg[@]}" --spp "$SPP" --sample-range "$range" --partial "$part" \
      "${options[@]}"
    ;;
  merge)
    CURTAIN_BIN=$curtain exec "$slurm_tools/merge.sbatch" samples "$OUTDIR" "$TASKS"
    ;;
  *)
    echo "usage: entry.sh render|merge (environment: SCENE SPP TASKS OUTDIR)" >&2
    exit 2
    ;;
esac
