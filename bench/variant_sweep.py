#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""Robustness over settings: the remesh sweep once per variant of the options.

    /usr/bin/python3 bench/variant_sweep.py [--threads N] [--out-dir DIR] [--only REGEX]
                                            [--variant NAME=OPTIONS ...] [--json F]

The default sweep (bench/remesh_sweep.py) runs every file at the default
settings; a user changes them. This runs it once per variant (by default:
the defaults, the feature angle at 20 and 45 degrees, dangling ridges of 1 h
and 0 kept, and the adaptive size) and prints, per variant, the runs that
fail, the runs that exit 0 with an invalid mesh (not edge-manifold where the
input is, crossing triangles where it has none, and so on: the sweep's
checks), the folds and the median mean quality. `--variant NAME=OPTIONS`
(repeatable) replaces the list; OPTIONS are passed to surface-remesh, split
at spaces, and `adaptive` stands for --adaptive-size. Each variant's sweep
snapshots the tool at its start. A measurement, not a test: exit 0 unless a
sweep cannot run.
"""
import argparse
import json
import os
import subprocess
import sys

DEFAULT_VARIANTS = [
    ("default", ""),
    ("feature-angle-20", "--feature-angle 20"),
    ("feature-angle-45", "--feature-angle 45"),
    ("dangling-1", "--dangling-line-length 1"),
    ("dangling-0", "--dangling-line-length 0"),
    ("adaptive", "adaptive"),
]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--threads", type=int, default=2, help="passed to the sweeps (default 2)")
    parser.add_argument("--out-dir", default="/tmp/dsr-variants", help="scratch folder (default: %(default)s)")
    parser.add_argument("--only", help="only files whose relative path matches this regex")
    parser.add_argument("--variant", action="append", default=[],
                        help="NAME=OPTIONS (repeatable), replacing the default list")
    parser.add_argument("--json", help="also write the per-variant summaries to this JSON file")
    args = parser.parse_args(argv)
    variants = []
    for item in args.variant:
        name, sep, options = item.partition("=")
        if not sep or not name:
            parser.error("--variant wants NAME=OPTIONS, not %r" % item)
        variants.append((name, options))
    variants = variants or DEFAULT_VARIANTS
    sweep = os.path.join(os.path.dirname(os.path.abspath(__file__)), "remesh_sweep.py")
    results = []
    for name, options in variants:
        out = os.path.join(args.out_dir, name)
        summary_path = os.path.join(args.out_dir, name + ".json")
        command = [sys.executable, sweep, "--threads", str(args.threads), "--out-dir", out,
                   "--json", summary_path]
        if args.only:
            command += ["--only", args.only]
        for option in options.split():
            if option == "adaptive":
                command.append("--adaptive-size")
            else:
                command.append("--tool-option=" + option)
        os.makedirs(args.out_dir, exist_ok=True)
        print("variant %s: %s" % (name, " ".join(command[2:])), flush=True)
        with open(os.path.join(args.out_dir, name + ".log"), "w") as log:
            done = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT)
        if done.returncode != 0 or not os.path.exists(summary_path):
            print("variant_sweep: the sweep of %s failed (exit %d); see %s.log"
                  % (name, done.returncode, os.path.join(args.out_dir, name)), file=sys.stderr)
            return 1
        with open(summary_path) as stream:
            data = json.load(stream)
        rows, summary = data["rows"], data["summary"]
        valid = [r for r in rows if r.get("valid") == "yes"]
        folds = [(r["file"], r["relative"], r["folds"]) for r in valid if r.get("folds")]
        failing = ["%s @ %g" % (r["file"], r["relative"]) for r in rows if r["status"] != "ok"]
        results.append({
            "variant": name, "options": options, "runs": summary["runs"], "valid": summary["valid"],
            "failing": failing, "exit0_invalid": summary["exit0_invalid"],
            "folds": sum(f[2] for f in folds), "fold_runs": len(folds),
            "median_mean_quality": summary["median_mean_quality_valid"],
        })
    print()
    print("| variant | runs | valid | failing | exit 0 but invalid | folds (runs) | median mean q |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for r in results:
        q = r["median_mean_quality"]
        print("| %s | %d | %d | %d | %d | %d (%d) | %s |" % (
            r["variant"], r["runs"], r["valid"], len(r["failing"]), len(r["exit0_invalid"]),
            r["folds"], r["fold_runs"], "-" if q is None else "%.4f" % q))
    for r in results:
        for what in r["failing"]:
            print("%s: fails: %s" % (r["variant"], what))
        for what in r["exit0_invalid"]:
            print("%s: exit 0 but invalid: %s" % (r["variant"], what))
    if args.json:
        with open(args.json, "w") as stream:
            json.dump(results, stream, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
