#!/usr/bin/env bash
# The one mapping from a task's index to its share of the samples, used by Slurm (render_task.sbatch)
# and Kubernetes (tools/k8s/entry.sh) alike:
#   tools/slurm/task_range.sh SPP TASKS INDEX     prints FIRST:END (samples FIRST..END-1)
#   . tools/slurm/task_range.sh; task_range SPP TASKS INDEX      the same as a shell function
# Task INDEX (0-based, < TASKS) gets [floor(INDEX*SPP/TASKS), floor((INDEX+1)*SPP/TASKS)): the TASKS
# ranges tile 0..SPP with no gap or overlap and their sizes differ by at most one sample.
# TASKS above SPP would leave a task no samples and is refused (exit 2). SPP*TASKS < 2^63.
task_range() {
  if [ $# -ne 3 ]; then
    echo "usage: task_range.sh SPP TASKS INDEX" >&2
    return 2
  fi
  local spp=$1 tasks=$2 index=$3 v
  for v in "$spp" "$tasks" "$index"; do
    [[ "$v" =~ ^[0-9]+$ ]] || { echo "task_range: '$v' is not a non-negative integer" >&2; return 2; }
  done
  if ((spp < 1 || tasks < 1)); then
    echo "task_range: SPP ($spp) and TASKS ($tasks) must be at least 1" >&2
    return 2
  fi
  if ((tasks > spp)); then
    echo "task_range: $tasks tasks for $spp samples would leave tasks without samples" >&2
    return 2
  fi
  if ((index >= tasks)); then
    echo "task_range: index $index is not below the task count $tasks" >&2
    return 2
  fi
  echo "$((index * spp / tasks)):$(((index + 1) * spp / tasks))"
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  task_range "$@"
fi
