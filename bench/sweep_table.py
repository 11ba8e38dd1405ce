#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""Markdown tables of a remesh sweep's figures, per file and size.

    /usr/bin/python3 bench/sweep_table.py SWEEP.json [--timings | --criteria]

SWEEP.json is what ``bench/remesh_sweep.py --json SWEEP.json`` writes. One
row per run: the issue's figures (mean quality, low-quality fraction, smallest
angle over all triangles and away from corners, edges in the size band, the
two-sided distance over h (vertex-sampled by the sweep: d out/h, d mean/h,
d in/h; and the report's, sampled over both surfaces' areas: the larger of
its two means, and of its two maxima), feature recall and precision, intersecting pairs
of the output and of the prepared input, patches meshed from their host faces
by the local remesher, output triangles per second) and the result; the
recall is also given against the lines the remesher kept (its second output),
which counts a ridge kept as a line where the new triangles beside it meet at
less than the feature angle (not the issue's measure). With ``--timings``, a second
table gives the stage timings of every successful run (seconds, one thread
when the sweep ran with ``--threads 1``). A measurement, not a test: exit 0.
"""
import argparse
import json
import sys


def fmt(value, spec):
    return "-" if value is None else spec % value


def report_distance(row, kind):
    """The larger of the report's two `kind` (mean or max) distances over h,
    sampled over the areas of both surfaces (report section distance)."""
    distance = (row.get("report") or {}).get("distance") or {}
    values = [distance.get("%s_%s_relative" % (kind, way)) for way in ("out_to_in", "in_to_out")]
    return None if None in values else max(values)


# The remesher issue's criteria, each (name, test of one valid run's row or
# None where it does not apply). Distances are the report's, sampled over
# the areas of both surfaces (the vertex-sampled ones of the sweep are 0 out
# to in by construction: every output point lies on the input).
CRITERIA = (
    ("mean q >= 0.98", lambda r, q: q["mean_quality"] >= 0.98),
    ("q < 0.5 on at most 0.2%", lambda r, q: q["low_quality_fraction"] <= 0.002),
    ("no unforced angle below 25", lambda r, q: q["minimum_angle_unforced"] >= 25.0),
    ("no angle above 130", lambda r, q: q["maximum_angle"] <= 130.0),
    ("edges in band >= 95%", lambda r, q: q["edges_in_band"] >= 0.95),
    ("recall >= 0.995", lambda r, q: None if r.get("feature_recall") is None
     else r["feature_recall"] >= 0.995),
    ("precision >= 0.98", lambda r, q: None if r.get("feature_precision") is None
     else r["feature_precision"] >= 0.98),
    ("recall and precision", lambda r, q: None if r.get("feature_recall") is None or
     r.get("feature_precision") is None
     else r["feature_recall"] >= 0.995 and r["feature_precision"] >= 0.98),
    ("recall against the kept lines >= 0.995 (not the issue's)", lambda r, q: None
     if r.get("feature_recall_lines") is None else r["feature_recall_lines"] >= 0.995),
    ("two-sided mean distance < 0.01 h", lambda r, q: None if report_distance(r, "mean") is None
     else report_distance(r, "mean") < 0.01),
    ("two-sided Hausdorff < 0.2 h", lambda r, q: None if report_distance(r, "max") is None
     else report_distance(r, "max") < 0.2),
)


def print_criteria(rows):
    """How many valid runs meet each criterion (of those where it applies)."""
    valid = [r for r in rows if r["status"] == "ok" and r.get("valid") == "yes"]
    rates = sorted(r["triangles_per_s"] for r in valid if r.get("triangles_per_s"))
    print("runs: %d, valid: %d; median triangles/s %s" % (
        len(rows), len(valid), "%.0f" % rates[len(rates) // 2] if rates else "-"))
    print()
    print("| criterion | runs meeting it | of |")
    print("|---|---:|---:|")
    for name, test in CRITERIA:
        results = [test(r, r["report"]["quality"]) for r in valid]
        applies = [x for x in results if x is not None]
        print("| %s | %d | %d |" % (name, sum(1 for x in applies if x), len(applies)))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("sweep", help="the JSON file of bench/remesh_sweep.py --json")
    parser.add_argument("--timings", action="store_true", help="also print the stage timings")
    parser.add_argument("--criteria", action="store_true",
                        help="print only the count of runs that meet each of the issue's criteria")
    args = parser.parse_args(argv)
    with open(args.sweep) as stream:
        rows = json.load(stream)["rows"]
    if args.criteria:
        print_criteria(rows)
        return 0
    columns = (  # header, row -> text
        ("tris", lambda r: fmt(r.get("triangles"), "%d")),
        ("mean q", lambda r: fmt(r.get("mean_quality"), "%.3f")),
        ("q<0.5", lambda r: fmt(r.get("low_quality_fraction"), "%.4f")),
        ("min angle", lambda r: fmt(r.get("minimum_angle"), "%.1f")),
        ("min away from corners", lambda r: fmt(r.get("minimum_angle_away_from_corners"), "%.1f")),
        ("max away from corners", lambda r: fmt(r.get("maximum_angle_away_from_corners"), "%.1f")),
        ("min unforced", lambda r: fmt(r.get("minimum_angle_unforced"), "%.1f")),
        ("max angle", lambda r: fmt(r.get("maximum_angle"), "%.1f")),
        ("in band", lambda r: fmt(r.get("edges_in_band"), "%.3f")),
        ("d out/h", lambda r: fmt(r.get("dmax_h"), "%.2g")),
        ("d mean/h", lambda r: fmt(r.get("dmean_h"), "%.2g")),
        ("d in/h", lambda r: fmt(r.get("dback_max_h"), "%.2f")),
        ("mean 2-sided/h", lambda r: fmt(report_distance(r, "mean"), "%.4f")),
        ("Hausdorff/h", lambda r: fmt(report_distance(r, "max"), "%.3f")),
        ("recall", lambda r: fmt(r.get("feature_recall"), "%.3f")),
        ("precision", lambda r: fmt(r.get("feature_precision"), "%.3f")),
        ("recall on lines", lambda r: fmt(r.get("feature_recall_lines"), "%.3f")),
        ("x", lambda r: fmt(r.get("intersecting_pairs"), "%d")),
        ("x in", lambda r: fmt(r.get("intersecting_pairs_in"), "%d")),
        ("folds", lambda r: fmt(r.get("folds"), "%d")),
        ("local", lambda r: fmt(((r.get("report") or {}).get("mesh") or {}).get("local_remeshed_patches"), "%d")),
        ("tri/s", lambda r: fmt(r.get("triangles_per_s"), "%.0f")),
        ("MB", lambda r: fmt(r.get("peak_mb"), "%.0f")),
    )
    print("| file | h | " + " | ".join(name for name, _ in columns) + " | result |")
    print("|---|---|" + "---:|" * len(columns) + "---|")
    for r in rows:
        h = "d/%d" % round(1.0 / r["relative"])
        if r["status"] != "ok":
            message = (r.get("message") or r["status"]).replace("|", "/")
            print("| %s | %s | " % (r["file"], h) + " | ".join("-" for _ in columns) +
                  " | %s |" % message[:90])
            continue
        print("| %s | %s | " % (r["file"], h) + " | ".join(text(r) for _, text in columns) +
              " | %s |" % ("valid" if r.get("valid") == "yes" else "INVALID (%s)" % r.get("valid")))
    if not args.timings:
        return 0
    stages = ("prepare", "features", "lines", "mesh", "improvement", "recovery", "assembly")
    print()
    print("| file | h | " + " | ".join(stages) + " |")
    print("|---|---|" + "---:|" * len(stages))
    for r in rows:
        if r["status"] != "ok" or not r.get("report"):
            continue
        timings = r["report"].get("timings_s", {})
        print("| %s | d/%d | %s |" % (r["file"], round(1.0 / r["relative"]),
                                      " | ".join(fmt(timings.get(s), "%.3f") for s in stages)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
