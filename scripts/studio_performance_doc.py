#!/usr/bin/env python3
"""Writes the "## Editor" section of docs/performance.md from a bench_studio JSON run.

Usage: studio_performance_doc.py BENCH.json MACHINE LOAD DOC.md
The section is replaced where DOC.md has one (up to the next "## " heading), appended otherwise.
Every ratio is between two figures of the same run."""
import json
import sys

bench_json, machine, load, doc = sys.argv[1:5]
run = json.load(open(bench_json))
ms = {}
counters = {}
for b in run["benchmarks"]:
    name = b["name"].split("/iterations")[0]
    ms[name] = b["real_time"]
    counters[name] = b
renderer = run["context"].get("gl_renderer", "unknown")


def t(name):
    return ms.get(name)


def fmt(x):
    if x is None:
        return "-"
    return f"{x:,.0f} ms" if x >= 100 else f"{x:.1f} ms"


def ratio(a, b):
    return "-" if a is None or b is None or b == 0 else f"{a / b:.1f}x"


camera = counters.get("Editor/CameraFrame/mesh:1", {})
lines = [
    "## Editor",
    "",
    "`scripts/bench-studio` (bench/bench_studio.cpp; `scripts/bench` runs it last): the editor's",
    "own renderer, offscreen frame cache and panels in a real 1280 x 800 window, every frame ended",
    "by `glFinish()` after the swap. Mesh: `mixed_mesh_1m()` (clipped Voronoi, triangles to",
    f"octagons, {camera.get('triangles', 0):,.0f} display triangles), against a 10k mixed mesh",
    f"timed in the same run. Renderer: {renderer}; {machine}; load {load} at the end.",
    "",
    "| frame or step | 1M elements | 10k elements | 1M / 10k |",
    "|---|---|---|---|",
]
rows = [
    ("idle or UI-only frame (cached picture blitted, panels drawn)", "Editor/IdleFrame"),
    ("camera-interaction frame (coarse stand-in, half resolution)", "Editor/CameraFrame"),
    ("first camera frame after a cycle (rebuilds the stand-in)", "Editor/CoarseBuild"),
    ("full redraw after a cycle (re-upload, every layer, blit, panels)", "Editor/FullRedraw"),
]
for label, name in rows:
    a, b = t(name + "/mesh:1"), t(name + "/mesh:0")
    lines.append(f"| {label} | {fmt(a)} | {fmt(b)} | {ratio(a, b)} |")
cyc, eng = t("Editor/Cycle/mesh:1"), t("Baseline/SmootherCycle/mesh:1")
cyc10, eng10 = t("Editor/Cycle/mesh:0"), t("Baseline/SmootherCycle/mesh:0")
lines += [
    "",
    "| one SSO cycle | 1M elements | 10k elements |",
    "|---|---|---|",
    f"| through the editor (Document step, undo snapshot, quality, re-upload) | {fmt(cyc)} | {fmt(cyc10)} |",
    f"| straight through the engine (`Smoother::step`), baseline | {fmt(eng)} | {fmt(eng10)} |",
    f"| editor / engine | {ratio(cyc, eng)} | {ratio(cyc10, eng10)} |",
    "",
    f"The 10k camera frame is a full redraw (the stand-in is used above 400,000 display triangles",
    f"in view); coarse triangles at 1M: {camera.get('coarse_triangles', 0):,.0f}. Under llvmpipe a",
    "frame's cost is per pixel as much as per triangle, so small meshes do not draw much faster",
    "than the stand-in; on a GPU every figure here would be far smaller.",
    "",
]
section = "\n".join(lines)

text = open(doc).read() if __import__("os").path.exists(doc) else ""
start = text.find("\n## Editor\n")
if text.startswith("## Editor\n"):
    start = 0
if start >= 0:
    head = text[:start + (0 if start == 0 else 1)]
    rest = text[start + 1:]
    nxt = rest.find("\n## ", 1)
    tail = rest[nxt + 1:] if nxt >= 0 else ""
    text = head + section + ("\n" + tail if tail else "")
else:
    text = text.rstrip("\n") + "\n\n" + section
open(doc, "w").write(text)
