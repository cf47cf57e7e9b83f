#!/usr/bin/env python3
"""Modelled wall time of a split render on a cluster with a slot for every task
(bench/scaling_cluster.md):

  W(T) = L + D * floor((T - 1) / Q) + t_s + t_x + W1 / T + m0 + m1 * T

  L   Slurm's latency with one task (submission to start plus the merge's dependency release), s
  D,Q the scheduler starts Q tasks per pass, passes D seconds apart
  t_s start-up per task (device, scene load, BVH, tables, upload and kernels), s
  t_x process exit and the rest of a task's wall outside start-up and render, s
  W1  the render's work on one slot (render seconds of all SPP samples), s
  m0, m1  merge wall: fixed, and per partial (at the image size modelled), s

  model_cluster.py --work W1 --startup t_s [--exit t_x] [--latency L] [--pass-delay D]
                   [--per-pass Q] [--merge0 m0] [--merge1 m1] [--tasks 1,2,4,...]

Prints, per task count: W(T), the speed-up W(1)/W(T), the share of the slots' time spent rendering
(W1 / (T * (t_s + t_x + W1/T))) and the render share of one task against its start-up.
"""
import argparse


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", type=float, required=True)
    ap.add_argument("--startup", type=float, required=True)
    ap.add_argument("--exit", type=float, default=0.07)
    ap.add_argument("--latency", type=float, default=6.0)
    ap.add_argument("--pass-delay", type=float, default=3.0)
    ap.add_argument("--per-pass", type=int, default=101)
    ap.add_argument("--merge0", type=float, default=0.02)
    ap.add_argument("--merge1", type=float, default=0.003)
    ap.add_argument("--tasks", default="1,2,4,10,30,100,300,1000")
    a = ap.parse_args()

    def wall(t):
        return (a.latency + a.pass_delay * ((t - 1) // a.per_pass) + a.startup + a.exit +
                a.work / t + a.merge0 + a.merge1 * t)

    print("| tasks | modelled wall s | speed-up | slot time rendering | render per task / start-up |")
    print("|---:|---:|---:|---:|---:|")
    for t in [int(x) for x in a.tasks.split(",")]:
        busy = a.work / (t * (a.startup + a.exit + a.work / t))
        print(f"| {t} | {wall(t):.1f} | {wall(1) / wall(t):.1f} | {100 * busy:.0f}% | "
              f"{a.work / t / a.startup:.2g} |")
    best = min(range(1, 100001), key=wall)
    print(f"\nfastest at T = {best} ({wall(best):.1f} s); a task's render equals its start-up at "
          f"T = {a.work / a.startup:.0f}")


if __name__ == "__main__":
    main()
