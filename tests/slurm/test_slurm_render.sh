#!/usr/bin/env bash
# CTest slurm_split_render (label slurm): a real single-node Slurm (tools/slurm/local_cluster.sh)
# runs a 4-task job array and its dependent merge (tools/slurm/submit.sh), and the merged image
# equals one machine's render of the same samples.
#   test_slurm_render.sh CURTAIN SOURCE_DIR WORK_DIR
# Steps: start the cluster (its own temp dir); submit scenes/soft_shadows.json, 96x64, 16 spp over
# 4 tasks; wait for the array and the merge (bounded); render the same 16 spp in one run; compare
# the EXRs (tests/slurm/exr_compare.py); negative control: a render with another seed must fail that
# comparison. The trap stops the daemons the test started, whatever happens, and keeps their logs
# in WORK_DIR/cluster-logs. Root is needed for the daemons: without it the test is skipped (77),
# except in CI (CI=true), where it fails (design.md).
set -euo pipefail
curtain=${1:?usage: test_slurm_render.sh CURTAIN SOURCE_DIR WORK_DIR}
src=${2:?}
work=${3:?}
t0=$SECONDS
SCENE=$src/scenes/soft_shadows.json
SPP=16
TASKS=4
SIZE=96x64
# Bound on the array + merge, in seconds (measured: see the summary line this test prints).
WAIT_TIMEOUT=120

if [ "$(id -u)" -ne 0 ]; then
  echo "slurm_split_render: needs root to start munged, slurmctld and slurmd"
  if [ "${CI:-}" = "true" ]; then exit 1; fi
  exit 77
fi
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -rf "$work"
mkdir -p "$work"
# The cluster lives in a short temp path: munge's socket path must fit a sockaddr_un (108 bytes).
cluster=$(mktemp -d /tmp/curtain-slurm.XXXXXX)
cleanup() {
  local rc=$?
  "$src/tools/slurm/local_cluster.sh" stop "$cluster" || true
  cp -r "$cluster/log" "$work/cluster-logs" 2>/dev/null || true
  rm -rf "$cluster"
  exit $rc
}
trap cleanup EXIT
trap 'exit 143' TERM INT  # a signal (e.g. CTest's timeout) still runs cleanup

"$src/tools/slurm/local_cluster.sh" start "$cluster"
. "$cluster/env.sh"

t_submit=$SECONDS
CURTAIN_BIN=$curtain "$src/tools/slurm/submit.sh" "$SCENE" "$SPP" "$TASKS" "$work/out" --size "$SIZE"
. "$work/out/jobs.env"
if ! "$src/tools/slurm/wait_jobs.sh" "$WAIT_TIMEOUT" "$ARRAY_JOB" "$MERGE_JOB"; then
  echo "slurm_split_render: the jobs did not all complete; their logs:"
  tail -n 30 "$work"/out/logs/* || true
  exit 1
fi
t_jobs=$((SECONDS - t_submit))
echo "--- merge job log"
cat "$work"/out/logs/merge_*.out

"$curtain" render "$SCENE" --spp "$SPP" --size "$SIZE" --exr "$work/single.exr" -o "$work/single.png"
"$curtain" render "$SCENE" --spp "$SPP" --size "$SIZE" --seed 7 --exr "$work/seed7.exr" \
  -o "$work/seed7.png" --quiet

# The merged image against the single run: max relative difference bound 1e-6 (issue 22);
# measured 2.96e-7 (pixel (47, 21) B, absolute 1.9e-6; build of 3553f81 on lavapipe), margin 3.4x.
python3 "$src/tests/slurm/exr_compare.py" "$work/out/image.exr" "$work/single.exr" --bound 1e-6
# Negative control: another seed's image differs far beyond the bound, so the comparison can fail.
if python3 "$src/tests/slurm/exr_compare.py" "$work/out/image.exr" "$work/seed7.exr" --bound 1e-6; then
  echo "slurm_split_render: the comparison accepted a render with another seed"
  exit 1
fi
echo "slurm_split_render: PASS: $TASKS tasks + merge in $t_jobs s, whole test $((SECONDS - t0)) s"
