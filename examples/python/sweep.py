#!/usr/bin/env python3
"""Plans a family of sipline problems with Dask, one task per problem, and prints a summary table.

Families (--family):
  kick    the paper's kick (examples/kick.yaml) for kicking-foot velocities 0.3 ... 0.8 m/s, and
          the tasks of the example robots: the 7-DoF arm's reach, the humanoid's foot lift and
          the planar arm's reach (tests/sip/data); minutes on a few cores
  kick20  the kick alone at 20 velocities 0.3 ... 0.8 m/s (the sweep's benchmark)
  planar  the planar 2-link swing at three torque limits of its elbow and the planar reach;
          seconds (what tests/python/test_sweep.py runs)
or any problem files given with --problems.

The tasks are sipline.Problem objects, changed by typed edits (Problem.with_target,
with_torque_limits) and pickled to the workers as they are. Each task writes the command line's
output folder OUT/TASK (result.write: solution.json, certificate.json, trajectory.csv,
models.json, and problem.yaml for an edited problem), so `sipline certify OUT/TASK/solution.json`,
`sipline view OUT/TASK` and `sipline plot OUT/TASK` work on it; OUT/summary.json holds the table.
--resume keeps the tasks of an earlier run whose folder holds a solution of the same problem (its
hash) and a certificate (an interrupted sweep goes on where it stopped).

The cluster is a LocalCluster on this machine (--workers processes, one thread each, the Dask
dashboard on --dashboard, ":8787" by default) unless --scheduler ADDRESS names a running Dask
scheduler (`dask scheduler`, then `dask worker ADDRESS` on each machine); its workers need the
sipline package, the problems' URDFs at the same paths and a shared file system for OUT.
--serial plans the tasks one after the other in this process (no Dask: the reference time).

Exit status: 0 when every task planned and ran (whatever its verdict), 1 when a task raised, 2
when no scheduler answers at --scheduler.
"""

import argparse
import json
import os
import pathlib
import socket
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "sip" / "data"


def kick_velocities(count):
    if count == 6:
        return [0.3, 0.4, 0.5, 0.6, 0.7, 0.8]
    return [round(0.3 + 0.5 * k / (count - 1), 4) for k in range(count)]


def kick_tasks(count):
    import sipline

    kick = sipline.Problem.load(str(ROOT / "examples" / "kick.yaml"))
    return [(f"kick_v{v:g}", kick.with_target("l_sole", 0.5, velocity=[v, None, None]))
            for v in kick_velocities(count)]


def family(name):
    """The (name, Problem) tasks of a family."""
    import sipline

    if name == "kick20":
        return kick_tasks(20)
    if name == "kick":
        return kick_tasks(6) + [(n, sipline.Problem.load(str(DATA / f"{n}.yaml")))
                                for n in ("arm7_reach", "humanoid_lift", "planar_reach")]
    swing = sipline.Problem.load(str(DATA / "planar_swing.yaml"))
    return [(f"planar_swing_elbow{limit:g}", swing.with_torque_limits({"joint2": limit}))
            for limit in (3.78, 4.5, 6.0)] + \
        [("planar_reach", sipline.Problem.load(str(DATA / "planar_reach.yaml")))]


def dynamic_malloc():
    """Gives glibc's malloc back its dynamic thresholds in a process started by a Dask nanny.

    A nanny starts its worker with MALLOC_TRIM_THRESHOLD_=65536 (distributed.nanny.pre-spawn-
    environ, so that freed memory goes back to the system): a threshold from the environment
    turns glibc's dynamic mmap threshold off, every block above 128 kB is then an mmap / munmap
    pair, and a kick's plan faults 13 times as many pages and takes 1.6 times the CPU (2.3 s
    against 1.6 s, measured). mallopt sets the thresholds to the dynamic ones' ceilings (mmap
    above 32 MiB, trim above 64 MiB). Nothing changes in a process without the variable (the
    serial run) or off glibc."""
    if "MALLOC_TRIM_THRESHOLD_" not in os.environ or not sys.platform.startswith("linux"):
        return
    import ctypes

    try:
        libc = ctypes.CDLL("libc.so.6")
    except OSError:
        return
    m_trim_threshold, m_mmap_threshold = -1, -3  # <malloc.h>
    libc.mallopt(m_mmap_threshold, 32 << 20)
    libc.mallopt(m_trim_threshold, 64 << 20)


def run_task(name, problem, out_dir, threads, dry_run=False):
    """Plans one task on a worker; writes its folder and returns its row of the summary."""
    import sipline  # imported on the worker

    dynamic_malloc()

    folder = pathlib.Path(out_dir) / name
    row = {"task": name, "source": problem.source, "folder": str(folder),
           "worker": f"{socket.gethostname()}:{os.getpid()}", "joints": problem.num_joints,
           "problem_hash": problem.hash}
    if dry_run:
        folder.mkdir(parents=True, exist_ok=True)
        (folder / "problem.yaml").write_text(problem.text)
        row.update(status="loaded")
        return row
    options = problem.plan_options()
    options.threads = threads
    # CPU seconds of the process (in a Dask worker: with its own threads' ~2 % of a core) and of
    # this thread (the whole plan's when threads = 1).
    start, cpu, thread_cpu = time.perf_counter(), time.process_time(), time.thread_time()
    result = sipline.plan(problem, options)
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
    thread_cpu = time.thread_time() - thread_cpu
    result.write(folder)
    cert = result.certificate
    row.update(status=result.status, duration=result.duration, objective=result.objective,
               proven=cert.proven, violated=cert.violated, undecided=cert.undecided,
               seconds=seconds, cpu_seconds=cpu,
               thread_cpu_seconds=thread_cpu, x_digest=result.to_dict()["motion_digest"])
    return row


def resumed_row(name, problem, out_dir):
    """The row of a task done in an earlier run (its folder holds a solution of this problem and a
    certificate), read from its files; None when it must be planned."""
    folder = pathlib.Path(out_dir) / name
    try:
        solution = json.loads((folder / "solution.json").read_text())
        summary = json.loads((folder / "certificate.json").read_text())["summary"]
    except (OSError, ValueError, KeyError):
        return None
    if solution.get("problem", {}).get("hash") != problem.hash:
        return None
    return {"task": name, "source": problem.source, "folder": str(folder), "worker": "resumed",
            "joints": len(solution["joints"]), "problem_hash": problem.hash,
            "status": solution["status"], "duration": solution["duration"],
            "objective": solution["objective"], "proven": summary["proven"],
            "violated": summary["violated"], "undecided": summary["undecided"],
            "seconds": solution["solver"]["seconds"], "x_digest": solution["motion_digest"]}


def table(rows):
    head = ["task", "joints", "status", "T [s]", "objective", "proven", "violated", "undecided",
            "time [s]", "cpu [s]", "worker"]
    lines = []
    for r in rows:
        if "error" in r:
            lines.append([r["task"], "", "error: " + r["error"], "", "", "", "", "", "", "", ""])
            continue
        planned = "duration" in r
        lines.append([r["task"], str(r["joints"]), r["status"],
                      f"{r['duration']:.4f}" if planned else "",
                      f"{r['objective']:.4g}" if planned else "",
                      str(r.get("proven", "")), str(r.get("violated", "")),
                      str(r.get("undecided", "")), f"{r['seconds']:.2f}" if planned else "",
                      f"{r['cpu_seconds']:.2f}" if "cpu_seconds" in r else "",
                      r.get("worker", "")])
    widths = [max(len(h), *(len(line[i]) for line in lines)) if lines else len(h)
              for i, h in enumerate(head)]

    def fmt(cells):
        return "  ".join(c.ljust(w) for c, w in zip(cells, widths)).rstrip()
    return "\n".join([fmt(head), fmt(["-" * w for w in widths])] + [fmt(line) for line in lines])


def error_row(name, e):
    return {"task": name, "error": f"{type(e).__name__}: {e}"}


def run_serial(tasks, out, args):
    rows, failed = [], 0
    for name, problem in tasks:
        try:
            rows.append(run_task(name, problem, str(out), args.threads, args.dry_run))
        except Exception as e:  # named in the table, the sweep goes on
            failed += 1
            rows.append(error_row(name, e))
        print(f"  {name}: {rows[-1].get('status', rows[-1].get('error'))}", flush=True)
    return rows, failed


def connect(args):
    """(client, cluster): the scheduler at --scheduler, else a new LocalCluster."""
    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        try:
            return Client(args.scheduler, timeout=args.connect_timeout), None
        except (OSError, TimeoutError) as e:
            raise ConnectionError(f"no Dask scheduler answers at {args.scheduler} within "
                                  f"{args.connect_timeout:g} s ({type(e).__name__}: {e}); start "
                                  "one with `dask scheduler` and workers with `dask worker "
                                  "ADDRESS`, or leave --scheduler out for a LocalCluster") from None
    dashboard = None if args.dashboard in ("", "none", "off") else args.dashboard
    cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                           host="127.0.0.1", dashboard_address=dashboard)
    return Client(cluster), cluster


def dashboard_text(client, cluster, args):
    """Where the Dask dashboard is, or why there is none."""
    if cluster is not None and args.dashboard in ("", "none", "off"):
        return "no dashboard (--dashboard none)"
    try:
        import bokeh  # noqa: F401  (the dashboard's web server)
    except ImportError:
        return "no dashboard here (Dask's needs bokeh, which Debian 12 does not package)"
    return f"dashboard {client.dashboard_link}"


def run_on_dask(tasks, out, args):
    """Runs the tasks on the cluster: (their rows, the number that raised)."""
    from dask.distributed import as_completed, progress

    start = time.perf_counter()
    client, cluster = connect(args)
    workers = len(client.scheduler_info()["workers"])
    print(f"sweep: {len(tasks)} tasks on {client.scheduler.address} ({workers} workers, up in "
          f"{time.perf_counter() - start:.1f} s), output in {out}, "
          f"{dashboard_text(client, cluster, args)}", flush=True)
    rows, failed = [], 0
    try:
        futures = {client.submit(run_task, name, problem, str(out), args.threads, args.dry_run,
                                 key=f"sipline-{name}", pure=False): name
                   for name, problem in tasks}
        if args.progress:
            progress(list(futures))  # Dask's progress bar, until every task is done
            print(flush=True)
        for future in as_completed(futures):
            name = futures[future]
            try:
                row = future.result()
            except Exception as e:  # a task that raised: named in the table, the sweep goes on
                failed += 1
                row = error_row(name, e)
            rows.append(row)
            if not args.progress:
                print(f"  {row['task']}: {row.get('status', row.get('error'))}", flush=True)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return rows, failed


def parse(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--family", choices=["kick", "kick20", "planar"], default="kick")
    parser.add_argument("--problems", nargs="+", metavar="YAML",
                        help="plan these problem files instead of a family")
    parser.add_argument("--only", nargs="+", metavar="TASK", help="run only these tasks")
    parser.add_argument("--out", default="out/sweep", help="output folder (default out/sweep)")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="a running Dask scheduler, e.g. tcp://HOST:8786 (default: a "
                             "LocalCluster on this machine)")
    parser.add_argument("--connect-timeout", type=float, default=10.0, metavar="SECONDS",
                        help="how long to wait for --scheduler to answer (default 10)")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    parser.add_argument("--dashboard", default=":8787", metavar="ADDRESS",
                        help="the LocalCluster's dashboard address (default :8787; none: off)")
    parser.add_argument("--no-progress", dest="progress", action="store_false",
                        help="a line per finished task instead of Dask's progress bar")
    parser.add_argument("--serial", action="store_true",
                        help="plan the tasks one after the other in this process (no Dask)")
    parser.add_argument("--threads", type=int, default=1, help="threads of each plan")
    parser.add_argument("--dry-run", action="store_true",
                        help="load every problem and write its text, plan none")
    parser.add_argument("--resume", action="store_true",
                        help="keep the tasks of OUT whose folder holds a solution of the same "
                             "problem and a certificate; plan the others")
    args = parser.parse_args(argv)
    if args.workers < 1 or args.threads < 0 or not args.connect_timeout > 0:
        parser.error("--workers must be >= 1, --threads >= 0, --connect-timeout > 0")
    return parser, args


def tasks_of(parser, args):
    import sipline

    if args.problems:
        tasks = []
        for p in args.problems:
            try:
                tasks.append((pathlib.Path(p).stem, sipline.Problem.load(p)))
            except ValueError as e:  # named in the table, the others go on
                tasks.append((pathlib.Path(p).stem, e))
    else:
        tasks = family(args.family)
    if args.only:
        unknown = set(args.only) - {name for name, _ in tasks}
        if unknown:
            parser.error(f"--only: no task named {', '.join(sorted(unknown))} "
                         f"(tasks: {', '.join(name for name, _ in tasks)})")
        tasks = [t for t in tasks if t[0] in args.only]
    names = [name for name, _ in tasks]
    if len(set(names)) != len(names):
        parser.error("two tasks have the same name (their folders would collide)")
    return tasks


def main(argv=None):
    parser, args = parse(argv)
    tasks = tasks_of(parser, args)
    names = [name for name, _ in tasks]
    out = pathlib.Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)

    rows = [error_row(name, p) for name, p in tasks if isinstance(p, Exception)]
    failed = len(rows)
    tasks = [(name, p) for name, p in tasks if not isinstance(p, Exception)]
    if args.resume and not args.dry_run:
        done = [r for r in (resumed_row(name, p, out) for name, p in tasks) if r is not None]
        if done:
            print(f"sweep: {len(done)} tasks resumed from {out}", flush=True)
        rows += done
        tasks = [t for t in tasks if t[0] not in {r["task"] for r in done}]

    start = time.perf_counter()
    if tasks:
        try:
            planned, raised = (run_serial if args.serial else run_on_dask)(tasks, out, args)
        except ConnectionError as e:
            print(f"sweep: {e}", file=sys.stderr)
            return 2
        rows += planned
        failed += raised
    wall = time.perf_counter() - start
    rows.sort(key=lambda r: names.index(r["task"]))
    (out / "summary.json").write_text(json.dumps(rows, indent=1) + "\n")
    print(table(rows))
    print(f"{len(tasks)} tasks planned in {wall:.1f} s wall; wrote {out / 'summary.json'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
