#!/usr/bin/env python3
"""Runs every measurement of docs/reproduction.md and writes the tables as Markdown.

Usage: tools/reproduce.py BUILD_DIR OUT_DIR [--threads N] [--quick]

BUILD_DIR holds a Release build with benchmarks (scripts/reproduce.sh makes it). Each plan's wall
time and peak resident memory are measured on its own process (os.wait4). The results go to
OUT_DIR/results.md (and are printed); every command's own output is kept next to it.
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path


def run_timed(cmd, log):
    """Runs cmd, output to log; returns (exit code, wall seconds, peak RSS in MB, CPU seconds)."""
    start = time.monotonic()
    with open(log, "w") as f:
        p = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(p.pid, 0)
    wall = time.monotonic() - start
    code = os.waitstatus_to_exitcode(status)
    return code, wall, usage.ru_maxrss / 1024.0, usage.ru_utime + usage.ru_stime


def run(cmd, log):
    """Runs cmd, output to log; returns (exit code, wall seconds, peak RSS in MB)."""
    return run_timed(cmd, log)[:3]


def torque_range(directory, joint):
    """The sampled range of joint's torque in directory's trajectory.csv, or None."""
    path = Path(directory) / "trajectory.csv"
    if not path.exists():
        return None
    import csv
    with open(path) as f:
        values = [float(r["tau:" + joint]) for r in csv.DictReader(f)]
    return (min(values), max(values)) if values else None


def machine():
    cpu = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    cxx = subprocess.run(["c++", "--version"], capture_output=True, text=True).stdout.splitlines()
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "os": platform.platform(),
        "compiler": cxx[0] if cxx else "unknown",
        "load": " ".join(f"{x:.2f}" for x in os.getloadavg()),
    }


def certificate_summary(directory):
    path = Path(directory) / "certificate.json"
    if not path.exists():
        return None
    c = json.loads(path.read_text())
    s = c["summary"]
    bad = [e for e in c["entries"] if e["status"] == "violated"]
    worst = None
    for e in bad:
        finite = [abs(b) for b in e["bounds"] if abs(b) < 1e299]
        scale = max(finite) if finite and max(finite) > 0 else 1.0
        rel = -e["margin"] / scale  # violation relative to the bound's magnitude
        if worst is None or rel > worst[0]:
            worst = (rel, e)
    return {"proven": s["proven"], "violated": s["violated"], "undecided": s["undecided"],
            "violated_rows": sorted({e["constraint"] for e in bad}), "worst": worst}


def figure_stats(models_path):
    """Per (order, remainder) of models.json: intervals whose enclosure misses the sampled
    range, the largest remainder width, the median overestimation (Figs. 1-2)."""
    m = json.loads(Path(models_path).read_text())
    rows = []
    for ms in m.get("models", []):
        iv = ms["intervals"]
        missed = [k for k, i in enumerate(iv) if i["enclosure"][0] > i["sampled"][0] or i["enclosure"][1] < i["sampled"][1]]
        width = max(i["remainder"][1] - i["remainder"][0] for i in iv)
        over = sorted((i["enclosure"][1] - i["enclosure"][0]) / (i["sampled"][1] - i["sampled"][0]) - 1.0
                      for i in iv if i["sampled"][1] > i["sampled"][0])
        med = over[len(over) // 2] if over else float("nan")
        rows.append(f"| {ms['order']} | {ms['remainder']} | {len(missed)} of {len(iv)} "
                    f"{'(' + ', '.join(map(str, missed)) + ')' if missed else ''} | {width:.2g} | {med:.2g} |")
    return [f"Figs. 1-2 row: {m.get('row')}", "",
            "| order | remainder | intervals whose enclosure misses a sampled value | max width of R | "
            "median overestimation |", "|---|---|---|---|---|"] + rows + [""]


def plan_row(out, name, directory, code, wall, rss):
    sol_path = Path(directory) / "solution.json"
    if not sol_path.exists():
        return f"| {name} | exit {code}, no solution | | | | {wall:.1f} | {rss:.0f} |"
    sol = json.loads(sol_path.read_text())
    s = sol["solver"]
    cert = certificate_summary(directory)
    cert_text = "–" if cert is None else f"{cert['proven']} / {cert['violated']} / {cert['undecided']}"
    return (f"| {name} | {sol['status']} | {s['outer_iterations']} / {s['inner_iterations']} | "
            f"{sol['objective']:.4g} | {sol['duration']:.3f} | {cert_text} | {wall:.1f} | {rss:.0f} |")


def robust_payload(sipline, out, threads):
    """The kick robust to the held ball's mass (docs/method.md, section 9): planned at both ends of
    the range, and for the nominal ball only; each certified on the whole range, the nominal plan
    also at three sampled payloads."""
    problem = "examples/kick_payload.yaml"
    md = ["## A certificate for a range of payloads (examples/kick_payload.yaml)", "",
          "| plan | status | outer / inner iterations | objective | T [s] | "
          "certificate proven / violated / undecided | wall [s] | peak RSS [MB] |",
          "|---|---|---|---|---|---|---|---|"]
    for name, sub, opts in [("robust (both ends of 0.1-1.0 kg)", "payload-corners", ["--uncertain", "corners"]),
                            ("nominal ball (0.55 kg) only", "payload-nominal", ["--uncertain", "nominal"])]:
        d = out / sub
        cmd = [sipline, "plan", problem, "--out", str(d), "--threads", str(threads),
               "--progress", "json"] + opts
        code, wall, rss = run(cmd, out / f"{sub}.log")
        md.append(plan_row(out, name, d, code, wall, rss))
    md += ["", "The nominal plan's certificate on the whole range, and at three sampled payloads:", "",
           "| certified for | proven / violated / undecided | violated rows (worst corner) |", "|---|---|---|"]
    d = out / "payload-nominal"
    if (d / "solution.json").exists():
        checks = [("the range 0.1-1.0 kg", None)] + [(f"{m} kg only", m) for m in ("0.25", "0.55", "0.85")]
        for label, mass in checks:
            cert = d / ("certificate.json" if mass is None else f"certificate-{mass}.json")
            if mass is not None:
                run([sipline, "certify", str(d / "solution.json"), "--out", str(cert), "--threads",
                     str(threads), "--at", f"payload[r_hand].mass={mass}"], out / f"payload-at-{mass}.log")
            if not cert.exists():
                md.append(f"| {label} | no certificate | |")
                continue
            c = json.loads(cert.read_text())
            s = c["summary"]
            bad = {}
            for e in c["entries"]:
                if e["status"] != "proven":
                    bad.setdefault(e["constraint"], e.get("corner", ""))
            rows = ", ".join(f"{k} ({v})" if v else k for k, v in sorted(bad.items())) or "none"
            md.append(f"| {label} | {s['proven']} / {s['violated']} / {s['undecided']} | {rows} |")
    return md + [""]


def simulation(sipline, out):
    """The plans replayed in MuJoCo (docs/simulate.md): tools/simulate_table.py --plan's table,
    when sipline was built with MuJoCo (otherwise a line saying so)."""
    md = ["## In a physics engine: certified and grid plans in MuJoCo (tools/simulate_table.py)", ""]
    probe = subprocess.run([sipline, "simulate", "--help"], capture_output=True, text=True)
    if "--kp" not in probe.stdout:
        return md + ["Not run: this sipline was built without MuJoCo (`sipline simulate` says how "
                     "to get it).", ""]
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import simulate_table
    dirs = simulate_table.plan_all(sipline, str(out / "sim"))
    lines, _ = simulate_table.table(sipline, dirs, [])
    simulate_table.figure(str(out / "sim" / "step_certified_vs_grid10.png"),
                          [str(out / "sim" / "step"), str(out / "sim" / "step-grid-10")])
    return md + lines + ["", f"Figure: {out / 'sim' / 'step_certified_vs_grid10.png'}", ""]


def machine_section(threads):
    """The table of the machine the measurements ran on."""
    m = machine()
    return ["## The machine", "", "| | |", "|---|---|",
            f"| CPU | {m['cpu']} |", f"| cores | {m['cores']} (plans use --threads {threads}) |",
            f"| OS | {m['os']} |", f"| compiler | {m['compiler']} |",
            f"| load average at start | {m['load']} |", ""]


def benchmarks(bench, build, out, problem, args):
    """The benchmarks: the taylor, bspline and dynamics layers' and, without --quick, whole plans
    and the optional IPOPT peer."""
    bench("table1", [str(build / "bench" / "sip" / "sip_table1"), problem, "7", "1"])
    bench("rnea", [str(build / "bench" / "dynamics" / "dynamics_bench"), "--benchmark_filter=Rnea",
                   "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true"])
    bench("taylor_tightness", [str(build / "bench" / "taylor" / "taylor_tightness")])
    bench("multivariate_tightness", [str(build / "bench" / "bspline" / "multivariate_tightness")])
    bench("bspline_tightness", [str(build / "bench" / "bspline" / "bspline_tightness")])
    if args.quick:
        return
    # Whole plans, one run each: compressed blocks and the line search, analytic vs Jet
    # Jacobians, the linear solvers, the scaling.
    plan_bench = str(build / "bench" / "sip" / "sip_plan_bench")
    bench("plan_jacobian", [plan_bench, "jacobian", problem])
    bench("plan_compress", [plan_bench, "compress", problem])
    bench("plan_jacobians", [plan_bench, "jacobians", problem])
    bench("plan_solvers", [plan_bench, "solvers", problem])
    bench("plan_scaling", [plan_bench, "scaling", problem, "tests/sip/data/arm7_reach.yaml"])
    # Optional (built only when IPOPT is installed): the peer baseline, IPOPT on a 100-instant
    # grid beside sipline's certified plan, its solutions in OUT/peer-ipopt.
    peer = build / "bench" / "peers" / "peer_ipopt"
    if peer.exists():
        bench("peer_ipopt", [str(peer), "run", problem, "--threads", str(args.threads),
                             "--out", str(out / "peer-ipopt")])


def violation_detail(name, cert):
    """The line of a plan whose certificate has violated pairs: how many, the worst."""
    rel, e = cert["worst"]
    return (f"- {name}: {cert['violated']} (constraint, interval) pairs violated between "
            f"samples, rows {', '.join(cert['violated_rows'])}; worst: {e['constraint']} on "
            f"interval {e['interval']}, enclosure [{e['enclosure'][0]:.4g}, "
            f"{e['enclosure'][1]:.4g}] against bounds [{e['bounds'][0]:.4g}, "
            f"{e['bounds'][1]:.4g}] "
            f"(margin {e['margin']:.3g}, {100 * rel:.2g} % of the bound; sampled witness "
            f"{e.get('witness', {}).get('value', float('nan')):.4g} at t = "
            f"{e.get('witness', {}).get('t', float('nan')):.4g} s)")


def grid_plans(sipline, out, problem, threads):
    """Table II's kick rows and grid versus certified: one plan per configuration, the
    violations of each, the figures of the certified plan."""
    md = ["## Plans (Table II and grid versus certified)", "",
          "| configuration | status | outer / inner iterations | objective | T [s] | "
          "certificate proven / violated / undecided | wall [s] | peak RSS [MB] |",
          "|---|---|---|---|---|---|---|---|"]
    configs = [
        ("taylor order 10, rigorous", "kick-10-rigorous", ["--order", "10", "--tighten-by-remainder", "on"]),
        ("taylor order 5, none", "kick-5-none", ["--order", "5", "--tighten-by-remainder", "off"]),
        ("grid, 10 instants", "kick-grid-10", ["--method", "grid", "--grid-points", "10"]),
        ("grid, 20 instants", "kick-grid-20", ["--method", "grid", "--grid-points", "20"]),
        ("grid, 100 instants", "kick-grid-100", ["--method", "grid", "--grid-points", "100"]),
    ]
    details = []
    for name, sub, opts in configs:
        d = out / sub
        cmd = [sipline, "plan", problem, "--out", str(d), "--threads", str(threads),
               "--progress", "json"] + opts
        code, wall, rss = run(cmd, out / f"{sub}.log")
        md.append(plan_row(out, name, d, code, wall, rss))
        cert = certificate_summary(d)
        if cert and cert["violated"]:
            details.append(violation_detail(name, cert))
    md += [""] + details + [""]
    if (out / "kick-10-rigorous" / "solution.json").exists():
        run([sipline, "plot", str(out / "kick-10-rigorous")], out / "plot.log")
        md += [f"Figures: {out / 'kick-10-rigorous' / 'plots'}", ""]
        models = out / "kick-10-rigorous" / "models.json"
        if models.exists():
            md += figure_stats(models)
    return md


def table2_plans(sipline, out):
    """Table II's other rows: the paper's parameterisation (free postures) and the harder kick
    (1 m/s at impact, self-collision rows), one thread each, with the support hip's torques."""
    md = ["## Plans (Table II: kick_paper.yaml and kick_fast.yaml)", "",
          "| problem | status | outer / inner iterations | objective | T [s] | "
          "certificate proven / violated / undecided | wall [s] | peak RSS [MB] | CPU [s] | "
          "support hip roll torque (RLEG_JOINT1) [N m] | support hip pitch torque (RLEG_JOINT2) [N m] |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
    for sub, file in [("kick-paper", "examples/kick_paper.yaml"), ("kick-fast", "examples/kick_fast.yaml")]:
        d = out / sub
        cmd = [sipline, "plan", file, "--out", str(d), "--threads", "1", "--progress", "json"]
        load = " ".join(f"{x:.1f}" for x in os.getloadavg())
        code, wall, rss, cpu = run_timed(cmd, out / f"{sub}.log")
        hips = []
        for joint in ("RLEG_JOINT1", "RLEG_JOINT2"):
            r = torque_range(d, joint)
            hips.append("–" if r is None else f"{r[0]:.2f} to {r[1]:.2f} ({r[1] - r[0]:.2f})")
        md.append(plan_row(out, file, d, code, wall, rss) + f" {cpu:.1f} | {hips[0]} | {hips[1]} |")
        md[-1] = md[-1].replace(f"| {file} |", f"| {file} (load {load}) |", 1)
    return md + [""]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build")
    ap.add_argument("out")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="benchmarks only (no plans)")
    args = ap.parse_args()
    build, out = Path(args.build), Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    sipline = str(build / "sip" / "sipline")
    problem = "examples/kick.yaml"
    md = machine_section(args.threads)

    def bench(name, cmd):
        code, wall, _ = run(cmd, out / f"{name}.txt")
        text = (out / f"{name}.txt").read_text()
        md.extend([f"### {name} (exit {code}, {wall:.1f} s)", "", "```", text.rstrip(), "```", ""])

    md += ["## Benchmarks", ""]
    benchmarks(bench, build, out, problem, args)
    if not args.quick:
        md += grid_plans(sipline, out, problem, args.threads)
        md += table2_plans(sipline, out)
        md += robust_payload(sipline, out, args.threads)
        solution = out / "payload-corners" / "solution.json"
        if solution.exists():
            bench("payload_tightness", [str(build / "bench" / "sip" / "sip_payload_tightness"),
                                        "examples/kick_payload.yaml", str(solution)])
        md += simulation(sipline, out)
    text = "\n".join(md) + "\n"
    (out / "results.md").write_text(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
