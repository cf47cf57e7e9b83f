#!/usr/bin/env bash
#SBATCH --job-name=curtain-merge
#SBATCH --cpus-per-task=1
# The merge after a split render (submit.sh runs it with --dependency=afterok:<array job>):
#   sbatch merge.sbatch MODE OUTDIR TASKS [MERGE_OPTION...]
# MODE samples: merges OUTDIR/parts/part_00000.exr .. part_(TASKS-1).exr into OUTDIR/image.png and
#   OUTDIR/image.exr, printing the merged error estimate (--report).
# MODE frames:FIRST: each frame's partial becomes OUTDIR/frames/frame_FFFFF.png and .exr.
# A missing partial fails the job naming it (curtain merge refuses gaps too).
set -euo pipefail
mode=$1 outdir=$2 tasks=$3
shift 3
curtain=${CURTAIN_BIN:-curtain}

case "$mode" in
  samples)
    parts=()
    for ((i = 0; i < tasks; ++i)); do
      part=$(printf '%s/parts/part_%05d.exr' "$outdir" "$i")
      [ -f "$part" ] || { echo "merge: $part is missing" >&2; exit 1; }
      parts+=("$part")
    done
    t0=$EPOCHREALTIME
    "$curtain" merge "${parts[@]}" -o "$outdir/image.png" --exr "$outdir/image.exr" --report "$@"
    echo "merged $tasks partials into $outdir/image.png and $outdir/image.exr," \
      "wall $(awk "BEGIN { printf \"%.3f\", $EPOCHREALTIME - $t0 }") s"
    ;;
  frames:*)
    first=${mode#frames:}
    mkdir -p "$outdir/frames"
    for ((i = 0; i < tasks; ++i)); do
      name=$(printf 'frame_%05d' $((first + i)))
      part=$outdir/parts/$name.exr
      [ -f "$part" ] || { echo "merge: $part is missing" >&2; exit 1; }
      "$curtain" merge "$part" -o "$outdir/frames/$name.png" --exr "$outdir/frames/$name.exr" "$@"
    done
    echo "wrote $tasks frames to $outdir/frames"
    ;;
  *)
    echo "merge: unknown mode '$mode' (samples or frames:FIRST)" >&2
    exit 2
    ;;
esac
