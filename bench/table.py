# SPDX-License-Identifier: LGPL-2.1-or-later
"""The one table `make bench` prints: job, ours, baseline, ratio, target, met / missed.

Each benchmark calls `record` for its headline figures; with $FA_BENCH_ROWS set, the rows go
to that file as JSON lines (otherwise nowhere: a benchmark run alone prints its own report).
`python3 bench/table.py ROWS` prints the table of a run, and the lines {"skipped": why} that
the run wrote for what it could not do.
"""
import argparse
import json
import math
import os
import statistics
import sys
import time


def median_ms(jobs):
    """The median wall time of the jobs (callables), in ms."""
    times = []
    for job in jobs:
        start = time.perf_counter()
        job()
        times.append(time.perf_counter() - start)
    return 1e3 * statistics.median(times)


def record(job, ours, baseline=None, target=None, unit="ms", lower_is_better=True):
    """One row.  With a baseline the target applies to ours / baseline, else to ours itself
    (in `unit`)."""
    path = os.environ.get("FA_BENCH_ROWS")
    if not path:
        return
    with open(path, "a") as out:
        out.write(json.dumps({"job": job, "ours": ours, "baseline": baseline, "target": target,
                              "unit": unit, "lower": lower_is_better}) + "\n")


def _cell(value, unit):
    return "-" if value is None else f"{value:.3g} {unit}".strip()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rows")
    args = parser.parse_args()
    lines = []
    if os.path.exists(args.rows):
        with open(args.rows) as rows_file:
            lines = [json.loads(line) for line in rows_file if line.strip()]
    rows = [line for line in lines if "job" in line]
    skipped = [line["skipped"] for line in lines if "skipped" in line]
    header = ("job", "ours", "baseline", "ratio", "target", "")
    table = [header]
    for row in rows:
        ratio = (row["ours"] / row["baseline"] if row["baseline"] else None)
        judged = ratio if row["baseline"] else row["ours"]
        target = row["target"]
        verdict = ""
        if target is not None and judged is not None and math.isfinite(judged):
            met = judged <= target if row["lower"] else judged >= target
            verdict = "met" if met else "missed"
        shown_target = "-" if target is None else (
            f"{'<=' if row['lower'] else '>='} {target:g}" + ("" if row["baseline"] else
                                                               f" {row['unit']}"))
        table.append((row["job"], _cell(row["ours"], row["unit"]),
                      _cell(row["baseline"], row["unit"]),
                      "-" if ratio is None else f"{ratio:.3g}", shown_target, verdict))
    widths = [max(len(str(r[i])) for r in table) for i in range(len(header))]
    for k, row in enumerate(table):
        print("  ".join(str(c).ljust(w) for c, w in zip(row, widths)).rstrip())
        if k == 0:
            print("  ".join("-" * w for w in widths))
    for item in skipped:
        print(f"skipped: {item}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
