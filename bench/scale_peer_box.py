#!/usr/bin/env python3
"""Scale figures of the peer case (bench/README.md "Scale"): the peer straw box widened along x
by a factor k (box 0.2 k x 0.2 m, 1973 k straws of 10 segments, the same fill density, plunger
and laws), run for a short stretch of the compression with `stemsim run`, on 1 and 2 threads.
Prints per run: segments, steps, wall time, cost per segment-step (wall x threads / (segments x
steps), in core-ns), the stage times, and the peak resident memory per segment (from the
process's own accounting, /usr/bin/time -v). Parallel efficiency = t1 / (2 t2).

usage: bench/scale_peer_box.py STEMSIM [--factors 0.5,1,2.5,5,10] [--duration 0.02]
                               [--threads 1,2] [--work DIR]
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def scaled_urdf(k):
    """The bench box (machines/bench-box/bench-box.urdf) with its x extent times k."""
    with open(os.path.join(ROOT, "machines/bench-box/bench-box.urdf")) as f:
        u = f.read()
    half = 0.1 * k
    reps = [
        ('<box size="0.22 0.22 0.01"/>', f'<box size="{2 * half + 0.02:.6g} 0.22 0.01"/>'),
        ('<box size="0.2 0.01 0.4"/>', f'<box size="{2 * half:.6g} 0.01 0.4"/>'),
        ('<origin xyz="-0.105 0 0.2" rpy="0 0 0"/>', f'<origin xyz="{-half - 0.005:.6g} 0 0.2" rpy="0 0 0"/>'),
        ('<origin xyz="0.105 0 0.2" rpy="0 0 0"/>', f'<origin xyz="{half + 0.005:.6g} 0 0.2" rpy="0 0 0"/>'),
        ('<box size="0.198 0.198 0.01"/>', f'<box size="{2 * half - 0.002:.6g} 0.198 0.01"/>'),
    ]
    for a, b in reps:
        if a not in u:
            sys.exit(f"bench-box.urdf changed: '{a}' not found")
        u = u.replace(a, b)
    return u


def scaled_scenario(k, urdf_path):
    with open(os.path.join(HERE, "peer-straw-box.yaml")) as f:
        s = f.read()
    half = 0.0985 + 0.1 * (k - 1.0)
    count = round(1973 * k)
    reps = [
        ("machine: ../machines/bench-box/bench-box.urdf", f"machine: {urdf_path}"),
        ("../machines/plate-press/", os.path.join(ROOT, "machines/plate-press") + "/"),
        ("count: 1973", f"count: {count}"),
        ("[[-0.0985, -0.0985, 0.0015], [0.0985, 0.0985, 0.1985]]",
         f"[[{-half:.6g}, -0.0985, 0.0015], [{half:.6g}, 0.0985, 0.1985]]"),
        ("area: 0.04,", f"area: {0.04 * k:.6g},"),
        ("plots: true", "plots: false"),
    ]
    for a, b in reps:
        if a not in s:
            sys.exit(f"peer-straw-box.yaml changed: '{a}' not found")
        s = s.replace(a, b)
    return s


def run(stemsim, scenario, out, threads, duration):
    cmd = ["/usr/bin/time", "-v", stemsim, "run", scenario, "--out", out, "--quiet",
           "--threads", str(threads), "--set", f"simulation.duration={duration}"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr).group(1))
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    return s, rss_kb


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("stemsim")
    ap.add_argument("--factors", default="0.5,1,2.5,5,10")
    ap.add_argument("--duration", type=float, default=0.02)
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--work", default=None)
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="scale-peer-box-")
    threads = [int(t) for t in a.threads.split(",")]
    print(f"# work dir {work}; simulated {a.duration} s of the compression per run")
    print("k segments threads steps wall_s core_ns_per_segment_step narrowphase_s joints_s "
          "integrate_s broadphase_s history_s peak_rss_MB bytes_per_segment")
    walls = {}
    for k in [float(x) for x in a.factors.split(",")]:
        d = os.path.join(work, f"k{k:g}")
        os.makedirs(d, exist_ok=True)
        urdf = os.path.join(d, "box.urdf")
        with open(urdf, "w") as f:
            f.write(scaled_urdf(k))
        scenario = os.path.join(d, "scenario.yaml")
        with open(scenario, "w") as f:
            f.write(scaled_scenario(k, urdf))
        for t in threads:
            s, rss_kb = run(a.stemsim, scenario, os.path.join(d, f"out{t}"), t, a.duration)
            seg, steps, wall = s["segments"], s["steps"], s["wall_time"]
            st = s["stage_time"]
            walls[(k, t)] = wall
            print(f"{k:g} {seg} {t} {steps} {wall:.2f} {wall * t / (seg * steps) * 1e9:.0f} "
                  f"{st['narrowphase']:.2f} {st['joints']:.2f} {st['integrate']:.2f} "
                  f"{st['broadphase']:.2f} {st['history']:.2f} {rss_kb / 1024:.1f} "
                  f"{rss_kb * 1024 / seg:.0f}", flush=True)
    if 1 in threads and 2 in threads:
        print("# parallel efficiency t1 / (2 t2):")
        for k in sorted({k for k, _ in walls}):
            if (k, 1) in walls and (k, 2) in walls:
                print(f"k={k:g} {walls[(k, 1)] / (2 * walls[(k, 2)]):.2f}")


if __name__ == "__main__":
    main()
