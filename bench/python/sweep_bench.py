#!/usr/bin/env python3
"""The sweep's benchmark (issue 34's target: a 20-problem kick sweep on a 2-worker LocalCluster in
at most 1.2 x (serial time / 2)): examples/python/sweep.py --family kick20 three ways in one run,
each plan on one thread (--threads 1, the same run_task in every mode):
  serial     --serial: the tasks one after the other in this process, no Dask;
  2 workers  a 2-worker LocalCluster (processes, one thread each), its start-up included;
  scheduler  --scheduler on `dask scheduler` and `dask worker --nworkers 2 --nthreads 1`
             processes on localhost, started (and their workers connected) before the sweep.
Prints, per mode, the wall time and its ratio to serial / 2, the cluster's start-up, the plans'
summed wall and CPU seconds (each plan's thread), the CPU of every process of the run (the sweep,
its LocalCluster, the scheduler and workers), the load average before and after, and whether the
three give the same motions bit for bit (the solutions' motion digests and certificates'
entries). Not run by ctest (timings vary with the machine's load); run it under `nice`.

The wall ratio needs two free cores: Linux shares a busy machine's CPU between sessions
(autogroup), so the two workers of a session share what one serial plan would get. The run's CPU
against the serial run's is the cost of going parallel whatever the load: on two free cores the
2-worker wall is about its CPU / 2 (plus the last task's tail).

Usage: PYTHONPATH=build/python python3 bench/python/sweep_bench.py [--out DIR] [--only TASK ...]
"""

import argparse
import json
import os
import pathlib
import re
import resource
import socket
import subprocess
import sys
import tempfile
import time

SWEEP = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python" / "sweep.py"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_dask(logs):
    """`dask scheduler` and a 2-process `dask worker` on localhost: (address, processes)."""
    from dask.distributed import Client

    address = f"tcp://127.0.0.1:{free_port()}"
    port = address.rsplit(":", 1)[1]
    procs = [subprocess.Popen([sys.executable, "-m", "dask", "scheduler", "--host", "127.0.0.1",
                               "--port", port, "--no-dashboard"],
                              stdout=open(logs / "scheduler.log", "w"), stderr=subprocess.STDOUT)]
    procs.append(subprocess.Popen([sys.executable, "-m", "dask", "worker", address, "--nworkers",
                                   "2", "--nthreads", "1", "--no-dashboard"],
                                  stdout=open(logs / "worker.log", "w"), stderr=subprocess.STDOUT))
    client = Client(address, timeout=120)
    client.wait_for_workers(2, timeout=300)
    client.close()
    return address, procs


def tree_cpu(procs):
    """CPU seconds (user + system) of these processes and their descendants so far."""
    import psutil  # a dependency of Dask's distributed

    total = 0.0
    for p in procs:
        try:
            root = psutil.Process(p.pid)
            for q in [root, *root.children(recursive=True)]:
                t = q.cpu_times()
                total += t.user + t.system
        except psutil.NoSuchProcess:
            pass
    return total


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(mode, out, extra, address=None, dask_procs=()):
    """One sweep; its figures. CPU: every process of the run (the sweep, and the LocalCluster's
    processes it reaps; with --scheduler, the scheduler's and workers' processes too)."""
    args = {"serial": ["--serial"],
            "2 workers": ["--workers", "2", "--dashboard", "none"],
            "scheduler": ["--scheduler", str(address), "--connect-timeout", "60"]}[mode]
    load = os.getloadavg()[0]
    cpu = children_cpu() + tree_cpu(dask_procs)
    r = subprocess.run([sys.executable, str(SWEEP), "--family", "kick20", "--threads", "1",
                        "--no-progress", "--out", str(out), *extra, *args],
                       capture_output=True, text=True)
    cpu = children_cpu() + tree_cpu(dask_procs) - cpu
    if r.returncode != 0:
        sys.exit(f"{mode}: sweep.py failed ({r.returncode}):\n{r.stdout[-3000:]}{r.stderr[-3000:]}")
    wall = float(re.search(r"planned in ([0-9.]+) s wall", r.stdout).group(1))
    up = re.search(r"workers, up in ([0-9.]+) s", r.stdout)
    rows = json.loads((out / "summary.json").read_text())
    entries = [json.loads((pathlib.Path(row["folder"]) / "certificate.json").read_text())["entries"]
               for row in rows]
    return {"wall": wall, "up": float(up.group(1)) if up else 0.0,
            "plans": sum(row["seconds"] for row in rows),
            "plan_cpu": sum(row["thread_cpu_seconds"] for row in rows), "cpu": cpu,
            "busiest": max(sum(row["thread_cpu_seconds"] for row in rows if row["worker"] == w)
                           for w in {row["worker"] for row in rows}),
            "load": (load, os.getloadavg()[0]),
            "same": ([row["x_digest"] for row in rows], entries), "tasks": len(rows)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=None)
    parser.add_argument("--only", nargs="+", metavar="TASK", help="a subset of the 20 tasks")
    args = parser.parse_args()
    out = args.out or pathlib.Path(tempfile.mkdtemp(prefix="sipline-sweep-bench-"))
    out.mkdir(parents=True, exist_ok=True)
    extra = ["--only", *args.only] if args.only else []
    results = {}
    for mode in ("serial", "2 workers"):
        results[mode] = run(mode, out / mode.replace(" ", "_"), extra)
        print(f"{mode}: {results[mode]['wall']:.1f} s", flush=True)
    address, procs = start_dask(out)
    try:
        results["scheduler"] = run("scheduler", out / "scheduler", extra, address, procs)
        print(f"scheduler: {results['scheduler']['wall']:.1f} s", flush=True)
    finally:
        for p in procs:
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
    serial = results["serial"]["wall"]
    print(f"\n{results['serial']['tasks']} kicks, {time.strftime('%Y-%m-%d %H:%M')}, "
          f"{os.cpu_count()} cores\n")
    print("| run | wall [s] | wall / (serial / 2) | cluster start-up [s] | plans' wall, summed [s] "
          "| plans' CPU, summed [s] | busiest worker's plans' CPU [s] | CPU of the run's "
          "processes [s] | CPU / serial's | load average (1 min) before, after |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for mode, r in results.items():
        print(f"| {mode} | {r['wall']:.1f} | {r['wall'] / (serial / 2):.2f} | {r['up']:.1f} | "
              f"{r['plans']:.1f} | {r['plan_cpu']:.1f} | {r['busiest']:.1f} | {r['cpu']:.1f} | "
              f"{r['cpu'] / results['serial']['cpu']:.2f} | {r['load'][0]:.1f}, "
              f"{r['load'][1]:.1f} |")
    same = all(r["same"] == results["serial"]["same"] for r in results.values())
    print(f"\nsame motions and certificates bit for bit in the three runs: {same}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
