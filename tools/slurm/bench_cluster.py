#!/usr/bin/env python3
"""Measures a split render on the local Slurm cluster (bench/scaling_cluster.md).

  tools/slurm/bench_cluster.py CURTAIN SCENE --size WxH --spp N --tasks 1,2,4,8 --work DIR
                              [--slots K]

Starts tools/slurm/local_cluster.sh (and stops it at the end, whatever happens), renders the scene
once on one process (the baseline), then for each task count submits the array and its merge
(submit.sh) and times it from submission to the merge's end (polling every 0.2 s). Prints one
Markdown row per run: wall, the tasks' mean wall, start-up (as the render summary reports it:
device, scene load, BVH, sample tables, upload and kernels), render time, and the merge's wall;
then the wall of `curtain merge` over the first 1, 2, 4, ... partials of the largest run.
"""
import argparse
import glob
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

TOOLS = os.path.dirname(os.path.abspath(__file__))
STARTUP = re.compile(r"start-up: ([\d.]+) s \(device ([\d.]+), scene load ([\d.]+), BVH ([\d.]+), "
                     r"sample tables ([\d.]+), upload and kernels ([\d.]+)\)")
RENDERED = re.compile(r"rendered (\d+) spp in ([\d.]+) s")
TASK_WALL = re.compile(r"task \d+: exit (\d+), wall ([\d.]+) s")
MERGE_WALL = re.compile(r"merged \d+ partials .* wall ([\d.]+) s")


def summary(text):
    """(start-up tuple, render seconds) from one render's summary lines."""
    s = STARTUP.search(text)
    r = RENDERED.search(text)
    if not s or not r:
        raise RuntimeError("no start-up or rendered line in:\n" + text)
    return tuple(float(x) for x in s.groups()), float(r.group(2))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("curtain")
    ap.add_argument("scene")
    ap.add_argument("--size", default="192x128")
    ap.add_argument("--spp", type=int, default=128)
    ap.add_argument("--tasks", default="1,2,4,8,16")
    ap.add_argument("--work", required=True)
    ap.add_argument("--slots", type=int, help="CPUs of the node (tasks at once); default nproc")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    env = dict(os.environ, CURTAIN_BIN=os.path.abspath(args.curtain), CURTAIN_WAIT_POLL="0.2")
    env.setdefault("XDG_RUNTIME_DIR", tempfile.mkdtemp())

    t0 = time.monotonic()
    single = subprocess.run([args.curtain, "render", args.scene, "--spp", str(args.spp), "--size",
                             args.size, "-o", os.path.join(args.work, "single.png")],
                            capture_output=True, text=True, env=env, check=True)
    single_wall = time.monotonic() - t0
    (startup, *_), render = summary(single.stderr + single.stdout)
    print(f"| single process | {single_wall:.2f} | | {startup:.2f} | {render:.2f} | |")

    cluster = tempfile.mkdtemp(prefix="curtain-slurm.", dir="/tmp")
    cluster_env = dict(env)
    if args.slots:
        cluster_env["CURTAIN_SLURM_CPUS"] = str(args.slots)
    subprocess.run([os.path.join(TOOLS, "local_cluster.sh"), "start", cluster], check=True,
                   env=cluster_env)
    env["SLURM_CONF"] = os.path.join(cluster, "slurm.conf")
    try:
        print("| tasks | wall s | task wall s (mean) | start-up s (mean: device, scene, BVH, "
              "tables, upload+kernels) | render s (mean) | merge s |")
        for tasks in [int(t) for t in args.tasks.split(",")]:
            out = os.path.join(args.work, f"tasks_{tasks}")
            subprocess.run(["rm", "-rf", out], check=True)
            t0 = time.monotonic()
            subprocess.run([os.path.join(TOOLS, "submit.sh"), args.scene, str(args.spp), str(tasks),
                            out, "--size", args.size], check=True, env=env, capture_output=True)
            jobs = dict(line.split("=") for line in open(os.path.join(out, "jobs.env")).read().split())
            subprocess.run([os.path.join(TOOLS, "wait_jobs.sh"), "600", jobs["ARRAY_JOB"],
                            jobs["MERGE_JOB"]], check=True, env=env, capture_output=True)
            wall = time.monotonic() - t0
            walls, startups, renders = [], [], []
            for log in glob.glob(os.path.join(out, "logs", "render_*.out")):
                text = open(log).read()
                st, r = summary(text)
                startups.append(st)
                renders.append(r)
                walls.append(float(TASK_WALL.search(text).group(2)))
            merge_text = open(glob.glob(os.path.join(out, "logs", "merge_*.out"))[0]).read()
            merge = float(MERGE_WALL.search(merge_text).group(1))
            mean_st = [statistics.mean(s[i] for s in startups) for i in range(6)]
            parts = ", ".join(f"{x:.3f}" for x in mean_st[1:])
            print(f"| {tasks} | {wall:.2f} | {statistics.mean(walls):.2f} | {mean_st[0]:.2f} "
                  f"({parts}) | {statistics.mean(renders):.3f} | {merge:.2f} |", flush=True)
        # Merge cost against the number of partials: the first k partials of the largest run.
        parts = sorted(glob.glob(os.path.join(out, "parts", "part_*.exr")))
        print("| partials merged | merge wall s |")
        k = 1
        while k <= len(parts):
            t0 = time.monotonic()
            subprocess.run([args.curtain, "merge", *parts[:k], "--allow-gaps", "--quiet", "--exr",
                            os.path.join(args.work, "merge_k.exr")], check=True, env=env,
                           capture_output=True)
            print(f"| {k} | {time.monotonic() - t0:.3f} |", flush=True)
            k *= 2
    finally:
        subprocess.run([os.path.join(TOOLS, "local_cluster.sh"), "stop", cluster])
        subprocess.run(["rm", "-rf", cluster])
    return 0


if __name__ == "__main__":
    sys.exit(main())
