#!/usr/bin/env python3
"""Checks the SVG plots of an `ece campaign report` directory against its report.json.

Usage: check_plots.py REPORT_DIR PLANNERS(comma-separated) success|nosuccess

time.svg (and success.svg when expected) must be well-formed XML, hold one series per planner
and panel kind (a P_success panel per anytime checkpoint too), and as many markers (class
"point") per series as the report has cells for that planner: time and P_success a point per
cell with a run that did not fail with ERROR, executed success a point per cell with executions. Exit status 1 with a message on the first mismatch.
"""
import json
import os
import sys
import xml.etree.ElementTree as ET

NS = "{http://www.w3.org/2000/svg}"


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def series(path):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        fail(f"{path} is not well-formed XML: {e}")
    if root.tag != NS + "svg":
        fail(f"{path}: root element is {root.tag}, not svg")
    out = {}
    for g in root.iter(NS + "g"):
        if g.get("class") != "series":
            continue
        key = (g.get("data-panel"), g.get("data-planner"))
        points = sum(1 for e in g.iter() if e.get("class") == "point")
        out[key] = out.get(key, 0) + points
    return out


def main():
    report, planners, want_success = sys.argv[1], sys.argv[2].split(","), sys.argv[3] == "success"
    lines = json.load(open(os.path.join(report, "report.json")))["results"]
    cells, executed = {}, {}
    for l in lines:
        if l.get("status") == "ERROR":
            continue
        cell = (l["problem"], json.dumps(l.get("overrides", {}), sort_keys=True))
        cells.setdefault(l["planner"], set()).add(cell)
        if l.get("execution", {}).get("trials", 0) > 0:
            executed.setdefault(l["planner"], set()).add(cell)
    expect = {("time", p): len(cells.get(p, ())) for p in planners}
    if want_success:
        expect.update({("p_success", p): len(cells.get(p, ())) for p in planners})
        expect.update({("executed", p): len(executed.get(p, ())) for p in planners})
        # A panel per anytime checkpoint, a point per cell as P_success's.
        checkpoints = max((len(l.get("checkpoints", [])) for l in lines), default=0)
        for k in range(checkpoints):
            expect.update({(f"p_success@{k}", p): len(cells.get(p, ())) for p in planners})
    got = series(os.path.join(report, "time.svg"))
    success = os.path.join(report, "success.svg")
    if os.path.exists(success) != want_success:
        fail(f"success.svg {'missing' if want_success else 'written without a noise axis'}")
    if want_success:
        got.update(series(success))
    if set(got) != set(expect):
        fail(f"series {sorted(got)} differ from the expected {sorted(expect)}")
    for key, n in sorted(expect.items()):
        if got[key] != n:
            fail(f"series {key}: {got[key]} points, expected {n}")
    for name in ["time.svg"] + (["success.svg"] if want_success else []):
        size = os.path.getsize(os.path.join(report, name))
        if size > 30000:
            fail(f"{name} is {size} bytes (limit 30 kB)")
    print(f"plots: {len(got)} series, {sum(got.values())} points, as the report's cells")


main()
