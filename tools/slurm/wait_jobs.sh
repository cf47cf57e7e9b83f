#!/usr/bin/env bash
# Waits, at most TIMEOUT seconds, until the given Slurm jobs (array jobs with all their tasks) have
# finished, then prints each one's final state:
#   tools/slurm/wait_jobs.sh TIMEOUT JOBID...
# Exit 0 when every job and task COMPLETED, 1 when any ended otherwise (FAILED, CANCELLED, TIMEOUT,
# ...), 124 when the time ran out first. Reads squeue (which keeps finished jobs for MinJobAge) and,
# for jobs it no longer lists, sacct where the cluster has accounting; every CURTAIN_WAIT_POLL
# seconds (default 1).
set -euo pipefail
(($# >= 2)) || { echo "usage: wait_jobs.sh TIMEOUT JOBID..." >&2; exit 2; }
timeout=$1
shift
ids=$(IFS=,; echo "$*")

# One "ID STATE" line per job or array task; a job neither command knows is UNKNOWN.
states() {
  local out id
  out=$(squeue -h -r -t all -j "$ids" -o '%i %T' 2>/dev/null || true)
  for id in "$@"; do
    if ! grep -qE "^${id}(_[0-9]+)? " <<<"$out"; then
      local acct
      acct=$(sacct -n -X -P -j "$id" -o JobID,State 2>/dev/null | tr '|' ' ' | awk '{print $1, $2}' || true)
      out+=$'\n'${acct:-"$id UNKNOWN"}
    fi
  done
  grep -v '^$' <<<"$out"
}

# States from which a job can still move on (squeue(1) "JOB STATE CODES"), and UNKNOWN.
unfinished='PENDING|RUNNING|CONFIGURING|COMPLETING|SUSPENDED|REQUEUED|REQUEUE_HOLD|REQUEUE_FED'
unfinished+='|RESIZING|SIGNALING|STAGE_OUT|UNKNOWN'
start=$SECONDS
while :; do
  now=$(states "$@")
  if ! grep -qE " ($unfinished)\$" <<<"$now"; then
    break
  fi
  if ((SECONDS - start >= timeout)); then
    echo "wait_jobs: still not finished after $timeout s:" >&2
    sed 's/^/  /' <<<"$now" >&2
    exit 124
  fi
  sleep "${CURTAIN_WAIT_POLL:-1}"
done
sort -V <<<"$now" | sed 's/^/wait_jobs: /'
echo "wait_jobs: finished after $((SECONDS - start)) s"
if grep -qvE ' COMPLETED$' <<<"$now"; then exit 1; fi
