#!/usr/bin/python3
"""The one table of scripts/bench-gpu: the issue's four targets, read from the
tables spt-bench printed (raster.txt, curve.txt, growth.txt in OUT_DIR).

Tables are found by their header line and columns by their names, so that
columns spt-bench adds later do not shift what is read here.
"""
import argparse
import os
import sys


def tables(path):
    """Every markdown table in the file: a list of dicts (header -> cell) per table."""
    found, header, rows = [], None, []
    with open(path) as text:
        for line in text:
            line = line.strip()
            if not line.startswith("|"):
                if header:
                    found.append((header, rows))
                header, rows = None, []
                continue
            cells = [c.strip() for c in line.strip("|").split("|")]
            if header is None:
                header = cells
            elif not all(set(c) <= set("-") for c in cells):
                rows.append(dict(zip(header, cells)))
    if header:
        found.append((header, rows))
    return found


def table_with(path, column):
    """The rows of the first table that has this column."""
    for header, rows in tables(path):
        if column in header:
            return rows
    return []


def first(rows, **wanted):
    for row in rows:
        if all(row.get(k) == v for k, v in wanted.items()):
            return row
    return None


def number(text):
    try:
        return float(text.rstrip("*"))
    except (TypeError, ValueError, AttributeError):
        return None


def verdict(value, limit):
    return "-" if value is None else ("yes" if value <= limit else "no")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out_dir")
    parser.add_argument("--scene", default="")
    parser.add_argument("--gpu", default="")
    parser.add_argument("--renderer", default="")
    parser.add_argument("--window", default="")
    parser.add_argument("--build-seconds", type=int, default=0)
    parser.add_argument("--wall-seconds", type=int, default=0)
    parser.add_argument("--software", action="store_true")
    args = parser.parse_args()
    path = {name: os.path.join(args.out_dir, name + ".txt") for name in ("raster", "curve", "growth")}
    seconds = {}
    for name in path:
        with open(os.path.join(args.out_dir, name + ".seconds")) as f:
            seconds[name] = int(f.read())
    sizes = {}
    for name in path:
        with open(path[name]) as f:
            head = f.readline().split(",")
        sizes[name] = head[1].strip() if len(head) > 1 else "?"

    out = []
    # (i) one repetition against the raster limit.
    rows = table_with(path["raster"], "median ms")
    spt, raster = first(rows, method="spt", LR="1"), first(rows, method="spt-raster", LR="1")
    if spt and raster:
        ratio = number(spt["median ms"]) / number(raster["median ms"])
        out.append(("(i) one repetition against the raster limit, %s" % sizes["raster"],
            "spt Sampled LR 1 %s ms / spt-raster %s ms" % (spt["median ms"], raster["median ms"]),
            "%.2fx" % ratio, "<= 1.5x", verdict(ratio, 1.5)))
    # (ii) spt's curve against vtk-pt's and vtk-resample's points.
    rows = table_with(path["curve"], "spt curve below")
    for method in ("vtk-pt", "vtk-resample"):
        row = first(rows, **{"spt depth": "Sampled", "method": method})
        if row:
            out.append(("(ii) error against time, %s, against %s" % (sizes["curve"], method),
                "%s: %s ms at RMSE %s; spt to that RMSE: %s ms" % (method, row["its ms"],
                    row["its RMSE"], row["spt ms to its RMSE"]),
                "%sx" % row["time ratio spt / it"], "spt curve below (<= 1x)",
                row["spt curve below"]))
    # (iii) progressive, time to vtk-pt's error.
    rows = table_with(path["curve"], "time to reach it (ms)")
    row = next((r for r in rows if "(vtk-pt's)" in r.get("target RMSE", "")), None)
    if row:
        reached = row["time to reach it (ms)"] != "not reached"
        ratio = number(row["x that method's frame time"]) if reached else None
        out.append(("(iii) progressive spt to vtk-pt's error, %s" % sizes["curve"],
            "RMSE %s reached after %s ms at LR %s" % (row["target RMSE"].split()[0],
                row["time to reach it (ms)"], row["LR then"]) if reached
            else "RMSE %s not reached" % row["target RMSE"].split()[0],
            "%.2fx vtk-pt's frame" % ratio if ratio is not None else "-", "<= 2x",
            verdict(ratio, 2.0) if reached else "no"))
    # (iv) the cost exponent.
    rows = table_with(path["growth"], "exponent")
    for method in ("spt", "spt-raster", "vtk-pt"):
        row = first(rows, method=method)
        if row:
            out.append(("(iv) cost exponent, %s, %s" % (sizes["growth"], method),
                "cells %s, ms %s" % (row["cells"], row["median ms"]), row["exponent"],
                "<= 1.05" if method == "spt" else "-",
                verdict(number(row["exponent"]), 1.05) if method == "spt" else "-"))
    if len(out) < 6:
        sys.exit("bench-gpu: a table spt-bench prints is missing or changed (see %s)" % args.out_dir)

    print()
    print("scripts/bench-gpu, scene %s: GPU %s; GL %s; SPT_RENDER_WINDOW=%s" %
          (args.scene, args.gpu, args.renderer, args.window))
    if args.software:
        print("SPT_BENCH_GPU_ALLOW_SOFTWARE=1: these are NOT GPU numbers")
    print()
    print("| target | measured | result | goal | met |")
    print("|---|---|---|---|---|")
    for line in out:
        print("| %s |" % " | ".join(line))
    if any("*" in cell for line in out for cell in line):
        print("\n* = spt's curve extended beyond the LRs measured (log-log)")
    print()
    print("wall time %d s: build %d s, raster %d s, curve and progressive %d s, growth %d s "
          "(tables and CSVs in %s)" % (args.wall_seconds, args.build_seconds, seconds["raster"],
              seconds["curve"], seconds["growth"], args.out_dir))


if __name__ == "__main__":
    main()
