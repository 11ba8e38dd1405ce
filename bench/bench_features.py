#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""Speed of host preparation + feature recovery in surface-remesh.

    /usr/bin/python3 bench/bench_features.py [--file F ...] [--repeat N]
        [--tool PATH] [--out-dir DIR] [--target M]

For each file (default ``../shared/data/large/igea_x4.vtp`` next to the
repository, 1.07 M triangles) runs ``surface-remesh FILE OUT
--features-only --quiet --report R.json`` N times with ``--threads 1`` and
N times with all threads (no ``--threads``), keeps the best run of each
(smallest prepare + features time) and prints: input triangles, the
report's ``timings_s.read``, ``timings_s.prepare``, ``timings_s.features``,
and the throughput in input triangles per second of prepare + features
(file reading and writing excluded), next to the target of 2 M triangles/s
on one core.

The timings are the tool's own (``--report``), so process start-up and
writing do not count. Run it on an otherwise idle machine: this one has
few cores and builds may be running.
"""

import argparse
import json
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_FILE = os.path.normpath(os.path.join(REPO, "..", "shared", "data", "large", "igea_x4.vtp"))


def run_once(tool, path, out_dir, threads):
    """One run; returns its report (dict). Raises RuntimeError on failure."""
    report_path = os.path.join(out_dir, "bench_report.json")
    output = os.path.join(out_dir, "bench_out.stl")  # binary STL: the cheapest to write
    if os.path.exists(report_path):
        os.remove(report_path)
    command = [tool, path, output, "--features-only", "--quiet", "--report", report_path]
    if threads:
        command += ["--threads", str(threads)]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
    if done.returncode != 0:
        raise RuntimeError("exit %d: %s\n  command: %s" % (done.returncode, done.stderr.decode(errors="replace").strip(),
                                                       " ".join(command)))
    with open(report_path) as handle:
        return json.load(handle)


def best_of(tool, path, out_dir, threads, repeat):
    """Best (smallest prepare + features) of ``repeat`` runs, plus the smallest read time."""
    best, reads = None, []
    for _ in range(repeat):
        report = run_once(tool, path, out_dir, threads)
        timings = report["timings_s"]
        work = timings["prepare"] + timings["features"]
        reads.append(timings["read"])
        if best is None or work < best[0]:
            best = (work, report)
    return best[0], min(reads), best[1]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--file", action="append", default=None,
                        help="surface to time (repeatable; default: %s)" % DEFAULT_FILE)
    parser.add_argument("--repeat", type=int, default=3, help="runs per setting, best kept (default: %(default)s)")
    parser.add_argument("--tool", default=os.path.join(REPO, "build", "bin", "surface-remesh"),
                        help="surface-remesh executable (default: %(default)s)")
    parser.add_argument("--out-dir", default="/tmp/dsr-bench-features", help="scratch folder (default: %(default)s)")
    parser.add_argument("--target", type=float, default=2.0,
                        help="target, million triangles per second on one core (default: %(default)s)")
    args = parser.parse_args(argv)
    if args.repeat < 1:
        parser.error("--repeat must be >= 1")
    if not os.access(args.tool, os.X_OK):
        parser.error("--tool %s is not an executable" % args.tool)
    files = args.file or [DEFAULT_FILE]
    os.makedirs(args.out_dir, exist_ok=True)

    status = 0
    print("best of %d runs; throughput = input triangles / (prepare + features); target %.1f M triangles/s "
          "on one core" % (args.repeat, args.target))
    header = "%-28s %10s %8s %8s %9s %9s %10s %11s  %s" % (
        "file", "triangles", "threads", "read s", "prepare s", "features s", "prep+feat s", "M tri/s", "")
    print(header)
    for path in files:
        name = os.path.basename(path)
        one = None
        for threads in (1, 0):
            try:
                work, read, report = best_of(args.tool, path, args.out_dir, threads, args.repeat)
            except (RuntimeError, OSError, ValueError, KeyError) as error:
                print("%-28s error: %s" % (name, error))
                status = 1
                break
            triangles = report["input"]["triangles"]
            rate = triangles / work / 1e6 if work > 0 else float("inf")
            used = int(report.get("system", {}).get("threads", threads or 0))
            if threads == 1:
                one = rate
                note = "target %.1f: %s" % (args.target, "met" if rate >= args.target else "NOT met (%.0f%%)"
                                            % (100.0 * rate / args.target))
            else:
                note = "speed-up %.2fx over 1 thread" % (rate / one) if one else ""
            timings = report["timings_s"]
            print("%-28s %10d %8s %8.3f %9.3f %10.3f %11.3f %11.2f  %s" % (
                name, triangles, "1" if threads == 1 else "all=%d" % used, read, timings["prepare"],
                timings["features"], work, rate, note))
            sys.stdout.flush()
    return status


if __name__ == "__main__":
    sys.exit(main())
