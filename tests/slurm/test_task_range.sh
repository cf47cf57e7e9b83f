#!/usr/bin/env bash
# CTest slurm_task_range (label slurm): the index-to-range mapping shared by Slurm and Kubernetes
# (tools/slurm/task_range.sh).
#   test_task_range.sh SOURCE_DIR
# 1. For each SPP below and every task count 1..SPP (and 4096 samples over 1 to 1,000 tasks): the
#    ranges tile 0..SPP in index order (the first starts at 0, each starts where the one before
#    ended, the last ends at SPP: no gap, no overlap) and each holds floor(SPP/TASKS) or
#    ceil(SPP/TASKS) samples (as even as possible).
# 2. Refusals: more tasks than samples, an index not below TASKS, a non-number, zero.
# 3. tools/k8s/entry.sh render maps JOB_COMPLETION_INDEX 0..TASKS-1 of render-job.yaml's SPP and
#    TASKS to ranges that tile 0..SPP, and the manifest's completions equal its TASKS.
# 4. Negative control: a ceil-sized mapping (ranges of ceil(SPP/TASKS) cut at SPP) fails check 1.
set -uo pipefail
src=${1:?usage: test_task_range.sh SOURCE_DIR}
. "$src/tools/slurm/task_range.sh"
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# The mapping under test in check 4: wrong on purpose (the last ranges come out short or empty).
ceil_range() {
  local size=$((($1 + $2 - 1) / $2)) first end
  first=$(($3 * size))
  end=$((first + size))
  ((first > $1)) && first=$1
  ((end > $1)) && end=$1
  echo "$first:$end"
}

# check_split MAPPING SPP TASKS: 0 when MAPPING's TASKS ranges tile 0..SPP as evenly as possible;
# otherwise prints the first problem and returns 1.
check_split() {
  local map=$1 spp=$2 tasks=$3 i r first end next=0 lo=$(($2 / $3)) hi=$((($2 + $3 - 1) / $3))
  for ((i = 0; i < tasks; ++i)); do
    # Through a file, not $(...): no fork per call (the loops below make ~9,400 calls).
    "$map" "$spp" "$tasks" "$i" >"$scratch" || { echo "spp $spp tasks $tasks index $i: refused"; return 1; }
    read -r r <"$scratch"
    first=${r%%:*}
    end=${r##*:}
    if ((first != next)); then
      echo "spp $spp tasks $tasks index $i: range $r starts at $first, expected $next (gap or overlap)"
      return 1
    fi
    if ((end - first < lo || end - first > hi)); then
      echo "spp $spp tasks $tasks index $i: range $r holds $((end - first)) samples, not $lo..$hi"
      return 1
    fi
    next=$end
  done
  if ((next != spp)); then
    echo "spp $spp tasks $tasks: ranges end at $next, not $spp"
    return 1
  fi
}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scratch=$work/range

# 1. Every split of each SPP.
splits=0
for spp in 1 2 3 7 16 64 100; do
  for ((tasks = 1; tasks <= spp; ++tasks)); do
    check_split task_range "$spp" "$tasks" >"$work/why" || fail "$(cat "$work/why")"
    splits=$((splits + 1))
  done
done
# A long render over up to 1,000 tasks (bench/scaling_cluster.md's range).
for tasks in 1 3 7 64 999 1000; do
  check_split task_range 4096 "$tasks" >"$work/why" || fail "$(cat "$work/why")"
  splits=$((splits + 1))
done
echo "task_range: $splits splits checked (SPP 1, 2, 3, 7, 16, 64, 100 with TASKS 1..SPP;" \
  "SPP 4096 with TASKS 1, 3, 7, 64, 999, 1000)"

# 2. Refusals, each exit status 2 with a message.
for args in "3 4 0" "16 4 4" "16 x 0" "0 1 0" "16 0 0" "16 4"; do
  # shellcheck disable=SC2086
  if out=$("$src/tools/slurm/task_range.sh" $args 2>&1); then
    fail "task_range.sh $args accepted: $out"
  elif [ -z "$out" ]; then
    fail "task_range.sh $args refused without a message"
  fi
done
echo "task_range: 6 refusals checked"

# 3. The Kubernetes entry script, through JOB_COMPLETION_INDEX, with the manifest's SPP and TASKS.
manifest=$src/tools/k8s/render-job.yaml
value_of() { grep -A1 "name: $1\$" "$manifest" | sed -n 's/.*value: "\{0,1\}\([^"]*\)"\{0,1\}$/\1/p'; }
k8s_spp=$(value_of SPP)
k8s_tasks=$(value_of TASKS)
completions=$(sed -n 's/^  completions: *\([0-9]*\)$/\1/p' "$manifest")
[ "$completions" = "$k8s_tasks" ] || fail "render-job.yaml: completions $completions, TASKS $k8s_tasks"
printf '#!/bin/sh\necho "$@"\n' >"$work/fake_curtain"
chmod +x "$work/fake_curtain"
k8s_range() {  # the range entry.sh passes to curtain for index $3
  JOB_COMPLETION_INDEX=$3 SPP=$1 TASKS=$2 OUTDIR=$work/out SCENE=builtin CURTAIN_BIN=$work/fake_curtain \
    "$src/tools/k8s/entry.sh" render | sed -n 's/.*--sample-range \([0-9]*:[0-9]*\) .*/\1/p'
}
if [ -n "$k8s_spp" ] && [ -n "$k8s_tasks" ]; then
  why=$(check_split k8s_range "$k8s_spp" "$k8s_tasks") || fail "k8s entry.sh: $why"
  echo "k8s entry.sh: SPP $k8s_spp over $k8s_tasks indices: $(for ((i = 0; i < k8s_tasks; ++i)); do
    printf '%s ' "$(k8s_range "$k8s_spp" "$k8s_tasks" $i)"; done)"
else
  fail "render-job.yaml: no SPP or TASKS value found"
fi

# 4. Negative control: the checker must reject an uneven mapping.
if check_split ceil_range 16 5 >/dev/null && check_split ceil_range 100 7 >/dev/null; then
  fail "the checker accepted the ceil-sized mapping"
else
  echo "negative control: the ceil-sized mapping is rejected ($(check_split ceil_range 16 5))"
fi

if ((failures)); then
  echo "slurm_task_range: $failures failures"
  exit 1
fi
echo "slurm_task_range: PASS"
