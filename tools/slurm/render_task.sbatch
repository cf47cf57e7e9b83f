#!/usr/bin/env bash
#SBATCH --job-name=curtain-render
#SBATCH --cpus-per-task=1
# One task of a split render (a Slurm job array; tools/slurm/submit.sh submits it):
#   sbatch --array=0-(TASKS-1) render_task.sbatch MODE SCENE SPP OUTDIR [RENDER_OPTION...]
# MODE samples: task i renders its share of the SPP samples (tools/slurm/task_range.sh) into
#   OUTDIR/parts/part_IIIII.exr.
# MODE frames:FIRST: task i renders frame FIRST+i, all SPP samples, into OUTDIR/parts/frame_FFFFF.exr
#   (RENDER_OPTION must carry --fps F).
# SCENE "builtin" is curtain's built-in scene. The environment names the tools folder
# (CURTAIN_SLURM_TOOLS), the binary (CURTAIN_BIN) and the task count (CURTAIN_TASKS); submit.sh
# exports all three. Without CURTAIN_TASKS, the task is SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN
# of SLURM_ARRAY_TASK_COUNT (a contiguous array).
set -euo pipefail
mode=$1 scene=$2 spp=$3 outdir=$4
shift 4
tools=${CURTAIN_SLURM_TOOLS:?CURTAIN_SLURM_TOOLS must name tools/slurm}
curtain=${CURTAIN_BIN:-curtain}
if [ -n "${CURTAIN_TASKS:-}" ]; then
  # The split's task count given (submit.sh does; so does a re-run of some tasks,
  # CURTAIN_TASKS=T sbatch --array=5,9 ...): the array ids are the task indices.
  index=${SLURM_ARRAY_TASK_ID:?not a job array task}
  count=$CURTAIN_TASKS
else
  index=$((${SLURM_ARRAY_TASK_ID:?not a job array task} - ${SLURM_ARRAY_TASK_MIN:-0}))
  count=$SLURM_ARRAY_TASK_COUNT
fi
# A CPU Vulkan (lavapipe) takes as many threads as the task was given CPUs, not the whole node.
export LP_NUM_THREADS=${LP_NUM_THREADS:-${SLURM_CPUS_PER_TASK:-1}}
scene_arg=()
if [ "$scene" != builtin ]; then scene_arg=("$scene"); fi
mkdir -p "$outdir/parts"
# Runs the render and ends the task with its status, after a line with the task's wall time
# (process start to exit, seconds; bench/scaling_cluster.md reads it).
run() {
  local t0=$EPOCHREALTIME status=0
  "$@" || status=$?
  echo "task $index: exit $status, wall $(awk "BEGIN { printf \"%.3f\", $EPOCHREALTIME - $t0 }") s"
  exit $status
}

case "$mode" in
  samples)
    range=$("$tools/task_range.sh" "$spp" "$count" "$index")
    part=$(printf '%s/parts/part_%05d.exr' "$outdir" "$index")
    echo "task $index of $count: samples $range of $spp -> $part"
    run "$curtain" render "${scene_arg[@]}" --spp "$spp" --sample-range "$range" --partial "$part" "$@"
    ;;
  frames:*)
    frame=$((${mode#frames:} + index))
    part=$(printf '%s/parts/frame_%05d.exr' "$outdir" "$frame")
    echo "task $index of $count: frame $frame, $spp samples -> $part"
    run "$curtain" render "${scene_arg[@]}" --spp "$spp" --frame "$frame" --partial "$part" "$@"
    ;;
  *)
    echo "render_task: unknown mode '$mode' (samples or frames:FIRST)" >&2
    exit 2
    ;;
esac
