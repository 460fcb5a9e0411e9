#!/usr/bin/env python3
"""Plans a family of sipline problems with Dask, one task per problem, and prints a summary table.

Families (--family):
  kick    the paper's kick (examples/kick.yaml) for kicking-foot velocities 0.3 ... 0.8 m/s, and
          the tasks of the example robots: the 7-DoF arm's reach, the humanoid's foot lift and
          the planar arm's reach (tests/sip/data); minutes on a few cores
  planar  the planar 2-link swing at three torque limits of its elbow and the planar reach;
          seconds (what tests/python/test_sweep.py runs)
or any problem files given with --problems.

Each task writes OUT/TASK/problem.yaml (the problem it planned: its URDF path made absolute, so the
folder can be re-certified with `sipline certify OUT/TASK/solution.json`), solution.json and
certificate.json; OUT/summary.json holds the table. --resume keeps the tasks of an earlier run
whose problem text is unchanged (an interrupted sweep goes on where it stopped). The cluster is a LocalCluster on this machine
(--workers processes, one thread each) unless --scheduler ADDRESS names a running Dask scheduler;
its workers need the sipline package and the same paths (a shared file system for OUT).

Exit status: 0 when every task planned and ran (whatever its verdict), 1 when a task raised.
"""

import argparse
import json
import os
import pathlib
import re
import socket
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]


def substitute(text, pattern, replacement, what):
    """text with the one match of `pattern` replaced; anything else is an error naming `what`."""
    new, count = re.subn(pattern, replacement, text, flags=re.M)
    if count != 1:
        raise ValueError(f"{what}: expected one match of {pattern!r}, found {count}")
    return new


def variant(path, name, replacements=()):
    """A task: the problem text of `path` with its URDF path made absolute and the replacements
    (pattern, text) applied."""
    path = pathlib.Path(path).resolve()
    text = path.read_text()
    match = re.search(r"^(\s*urdf:\s*)(\S+)", text, flags=re.M)
    if match is None:
        raise ValueError(f"{path}: no 'urdf:' key")
    urdf = (path.parent / match.group(2)).resolve()
    text = substitute(text, r"^(\s*urdf:\s*)(\S+)", lambda m: m.group(1) + str(urdf), str(path))
    for pattern, replacement in replacements:
        text = substitute(text, pattern, replacement, str(path))
    return {"name": name, "source": str(path), "text": text}


def kick_family():
    tasks = []
    for v in (0.3, 0.4, 0.5, 0.6, 0.7, 0.8):
        tasks.append(variant(ROOT / "examples" / "kick.yaml", f"kick_v{v:.1f}",
                             [(r"velocity: \[0\.5, free, free\]", f"velocity: [{v}, free, free]")]))
    data = ROOT / "tests" / "sip" / "data"
    tasks.append(variant(data / "arm7_reach.yaml", "arm7_reach"))
    tasks.append(variant(data / "humanoid_lift.yaml", "humanoid_lift"))
    tasks.append(variant(data / "planar_reach.yaml", "planar_reach"))
    return tasks


def planar_family():
    data = ROOT / "tests" / "sip" / "data"
    tasks = []
    for limit in (3.78, 4.5, 6.0):
        tasks.append(variant(data / "planar_swing.yaml", f"planar_swing_elbow{limit:g}",
                             [(r"joint2: 3\.78\}", f"joint2: {limit}}}")]))
    tasks.append(variant(data / "planar_reach.yaml", "planar_reach"))
    return tasks


def run_task(task, out_dir, threads, dry_run=False):
    """Plans one task on a worker; writes its folder and returns its row of the summary."""
    import sipline  # imported on the worker

    folder = pathlib.Path(out_dir) / task["name"]
    folder.mkdir(parents=True, exist_ok=True)
    problem_path = folder / "problem.yaml"
    problem_path.write_text(task["text"])
    problem = sipline.Problem.load(str(problem_path))
    row = {"task": task["name"], "source": task["source"], "folder": str(folder),
           "worker": f"{socket.gethostname()}:{os.getpid()}", "joints": problem.num_joints}
    if dry_run:
        row.update(status="loaded")
        return row
    options = problem.plan_options()
    options.threads = threads
    start = time.perf_counter()
    result = sipline.plan(problem, options)
    seconds = time.perf_counter() - start
    sipline.write_solution(str(folder / "solution.json"), result)
    cert = result.certificate
    sipline.write_certificate(str(folder / "certificate.json"), problem, cert)
    row.update(status=result.status, duration=result.duration, objective=result.objective,
               proven=cert.proven, violated=cert.violated, undecided=cert.undecided,
               seconds=seconds)
    return row


def resumed_row(task, out_dir):
    """The row of a task already done in an earlier run (same problem text, both files there),
    read from its files; None when it must be planned."""
    folder = pathlib.Path(out_dir) / task["name"]
    try:
        if (folder / "problem.yaml").read_text() != task["text"]:
            return None
        solution = json.loads((folder / "solution.json").read_text())
        summary = json.loads((folder / "certificate.json").read_text())["summary"]
    except (OSError, ValueError, KeyError):
        return None
    return {"task": task["name"], "source": task["source"], "folder": str(folder),
            "worker": "resumed", "joints": len(solution["joints"]), "status": solution["status"],
            "duration": solution["duration"], "objective": solution["objective"],
            "proven": summary["proven"], "violated": summary["violated"],
            "undecided": summary["undecided"], "seconds": solution["solver"]["seconds"]}


def table(rows):
    head = ["task", "joints", "status", "T [s]", "objective", "proven", "violated", "undecided",
            "time [s]", "worker"]
    lines = []
    for r in rows:
        if "error" in r:
            lines.append([r["task"], "", "error: " + r["error"], "", "", "", "", "", "", ""])
            continue
        planned = "duration" in r
        lines.append([r["task"], str(r["joints"]), r["status"],
                      f"{r['duration']:.4f}" if planned else "", f"{r['objective']:.4g}" if planned else "",
                      str(r.get("proven", "")), str(r.get("violated", "")),
                      str(r.get("undecided", "")), f"{r['seconds']:.2f}" if planned else "",
                      r.get("worker", "")])
    widths = [max(len(h), *(len(line[i]) for line in lines)) if lines else len(h)
              for i, h in enumerate(head)]
    fmt = lambda cells: "  ".join(c.ljust(w) for c, w in zip(cells, widths)).rstrip()
    return "\n".join([fmt(head), fmt(["-" * w for w in widths])] + [fmt(line) for line in lines])


def run_on_dask(tasks, out, args):
    """Runs the tasks on the cluster: (their rows, the number that raised)."""
    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               host="127.0.0.1", dashboard_address=None)
        client = Client(cluster)
    print(f"sweep: {len(tasks)} tasks on {client.scheduler.address} "
          f"({len(client.scheduler_info()['workers'])} workers), output in {out}", flush=True)
    rows, failed = [], 0
    try:
        futures = {client.submit(run_task, t, str(out), args.threads, args.dry_run,
                                 key=f"sipline-{t['name']}", pure=False): t for t in tasks}
        for future in as_completed(futures):
            task = futures[future]
            try:
                row = future.result()
            except Exception as e:  # a task that raised: named in the table, the sweep goes on
                failed += 1
                row = {"task": task["name"], "error": f"{type(e).__name__}: {e}"}
            rows.append(row)
            print(f"  {row['task']}: {row.get('status', row.get('error'))}", flush=True)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return rows, failed


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--family", choices=["kick", "planar"], default="kick")
    parser.add_argument("--problems", nargs="+", metavar="YAML",
                        help="plan these problem files instead of a family")
    parser.add_argument("--only", nargs="+", metavar="TASK", help="run only these tasks")
    parser.add_argument("--out", default="out/sweep", help="output folder (default out/sweep)")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="a running Dask scheduler, e.g. tcp://HOST:8786 (default: a "
                             "LocalCluster on this machine)")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    parser.add_argument("--threads", type=int, default=1, help="threads of each plan")
    parser.add_argument("--dry-run", action="store_true",
                        help="write and load every problem, plan none")
    parser.add_argument("--resume", action="store_true",
                        help="keep the tasks of OUT whose problem is unchanged and whose solution "
                             "and certificate exist; plan the others")
    args = parser.parse_args(argv)
    if args.workers < 1 or args.threads < 0:
        parser.error("--workers must be >= 1 and --threads >= 0")

    if args.problems:
        tasks = [variant(p, pathlib.Path(p).stem) for p in args.problems]
    else:
        tasks = kick_family() if args.family == "kick" else planar_family()
    if args.only:
        unknown = set(args.only) - {t["name"] for t in tasks}
        if unknown:
            parser.error(f"--only: no task named {', '.join(sorted(unknown))} "
                         f"(tasks: {', '.join(t['name'] for t in tasks)})")
        tasks = [t for t in tasks if t["name"] in args.only]
    names = [t["name"] for t in tasks]
    if len(set(names)) != len(names):
        parser.error("two tasks have the same name (their folders would collide)")
    out = pathlib.Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)

    rows, failed = [], 0
    if args.resume and not args.dry_run:
        for task in list(tasks):
            row = resumed_row(task, out)
            if row is not None:
                rows.append(row)
                tasks.remove(task)
        if rows:
            print(f"sweep: {len(rows)} tasks resumed from {out}", flush=True)

    if tasks:
        planned, failed = run_on_dask(tasks, out, args)
        rows += planned
    rows.sort(key=lambda r: names.index(r["task"]))
    (out / "summary.json").write_text(json.dumps(rows, indent=1) + "\n")
    print(table(rows))
    print(f"wrote {out / 'summary.json'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
