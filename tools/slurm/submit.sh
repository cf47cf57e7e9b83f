#!/usr/bin/env bash
# Splits one render over a Slurm job array and merges it in a dependent job:
#   tools/slurm/submit.sh SCENE SPP TASKS OUTDIR [--frames FIRST --fps F] [--only I,J,...]
#                         [--sbatch ARG]... [RENDER_OPTION...]
# Samples (default): TASKS array tasks each render an even share of the SPP samples
#   (tools/slurm/task_range.sh); the merge job (--dependency=afterok:<array job>) writes
#   OUTDIR/image.png and OUTDIR/image.exr, equal to `curtain render SCENE --spp SPP` run on one machine.
# Frames: --frames FIRST --fps F makes TASKS tasks render frames FIRST..FIRST+TASKS-1 of the scene's
#   animation at SPP samples each; the merge job writes OUTDIR/frames/frame_FFFFF.{png,exr}.
# --only I,J,...: run only those task indices of the TASKS (the others' partials are kept), then
#   merge all of them again: how a failed task is re-run.
# SCENE is a scene file (made absolute: tasks run in OUTDIR) or "builtin". RENDER_OPTION (--size,
# --seed, --max-depth, ...) goes to every task unchanged. --sbatch ARG goes to both sbatch calls
# (e.g. --sbatch --partition=gpu --sbatch --time=1:00:00). OUTDIR must be on storage every node sees.
# The binary is $CURTAIN_BIN, else `curtain` on PATH, else this checkout's build/curtain.
# Prints the two job ids and writes them to OUTDIR/jobs.env (ARRAY_JOB=, MERGE_JOB=);
# tools/slurm/wait_jobs.sh waits for them.
set -euo pipefail
tools=$(cd "$(dirname "$0")" && pwd)
usage() {
  sed -n '2,3p' "$0" | sed 's/^# //' >&2
  exit 2
}
(($# >= 4)) || usage
scene=$1 spp=$2 tasks=$3 outdir=$4
shift 4
mode=samples
only=""
sbatch_args=()
render_opts=()
while (($#)); do
  case "$1" in
    --frames) mode=frames:${2:?--frames needs FIRST}; shift 2 ;;
    --fps) render_opts+=(--fps "${2:?--fps needs F}"); shift 2 ;;
    --only) only=${2:?--only needs I,J,...}; shift 2 ;;
    --sbatch) sbatch_args+=("${2:?--sbatch needs an argument}"); shift 2 ;;
    *) render_opts+=("$1"); shift ;;
  esac
done
[[ "$tasks" =~ ^[1-9][0-9]*$ ]] || { echo "submit: TASKS '$tasks' must be a positive integer" >&2; exit 2; }
array=0-$((tasks - 1))
if [ -n "$only" ]; then
  for i in ${only//,/ }; do
    if ! [[ "$i" =~ ^[0-9]+$ ]] || ((i >= tasks)); then
      echo "submit: --only index '$i' is not in 0..$((tasks - 1))" >&2
      exit 2
    fi
  done
  array=$only
fi
if [ "$mode" = samples ]; then
  "$tools/task_range.sh" "$spp" "$tasks" 0 >/dev/null  # refuses TASKS > SPP before submitting
fi
if [ "$scene" != builtin ]; then
  [ -f "$scene" ] || { echo "submit: scene $scene not found" >&2; exit 2; }
  scene=$(cd "$(dirname "$scene")" && pwd)/$(basename "$scene")
fi
curtain=${CURTAIN_BIN:-$(command -v curtain || echo "$tools/../../build/curtain")}
[ -x "$curtain" ] || { echo "submit: no curtain binary at $curtain (set CURTAIN_BIN)" >&2; exit 2; }
curtain=$(cd "$(dirname "$curtain")" && pwd)/$(basename "$curtain")
mkdir -p "$outdir/logs" "$outdir/parts"
outdir=$(cd "$outdir" && pwd)

export CURTAIN_SLURM_TOOLS=$tools CURTAIN_BIN=$curtain CURTAIN_TASKS=$tasks
common=(--parsable --chdir="$outdir" --export=ALL "${sbatch_args[@]}")
array_job=$(sbatch "${common[@]}" --array="$array" --output="$outdir/logs/render_%A_%a.out" \
  "$tools/render_task.sbatch" "$mode" "$scene" "$spp" "$outdir" "${render_opts[@]}")
array_job=${array_job%%;*}
merge_job=$(sbatch "${common[@]}" --dependency="afterok:$array_job" --kill-on-invalid-dep=yes \
  --output="$outdir/logs/merge_%j.out" "$tools/merge.sbatch" "$mode" "$outdir" "$tasks")
merge_job=${merge_job%%;*}
printf 'ARRAY_JOB=%s\nMERGE_JOB=%s\n' "$array_job" "$merge_job" >"$outdir/jobs.env"
echo "submit: array job $array_job (tasks $array of $tasks, $mode)," \
  "merge job $merge_job (afterok:$array_job); logs in $outdir/logs"
