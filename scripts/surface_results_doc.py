#!/usr/bin/env python3
"""Writes docs/results-surface.md and its quality/error plot from the runs of scripts/surface-results.

Usage: surface_results_doc.py WORK LOAD CORES PEERS TOLERANCES OUT_MD OUT_SVG (standard library only).
"""
import json
import os
import sys

work, load_average, cores, peers, tolerances, out_md, out_svg = sys.argv[1:8]
tolerances = tolerances.split()
meshes = [("bunny", "Stanford bunny (assets/bunny.obj)"),
          ("bunny-jittered", "jittered bunny (generate jittered-surface --distortion 0.8)"),
          ("noisy-sphere", "noisy sphere (generate noisy-sphere --seed 1)"),
          ("sliver-sphere", "sliver sphere (noisy-sphere --seed 2 --distortion 0.6 --target-min 1e-4)"),
          ("holed-block", "holed block (generate holed-block --seed 1)"),
          ("quad-block", "quad holed block (generate holed-block --seed 1 --quads)"),
          ("gmsh-part", "Gmsh quad CAD part (tests/data/surface/gmsh-quad-part.obj)")]
runs = [("paper", "SSO-QEM as the paper (eq. 8-10, no projection)"),
        ("no-project", "default without projection"),
        ("no-features", "default, no feature lines"),
        ("no-polish", "default without the polish"),
        ("no-finish", "default without the worst-element pass"),
        ("no-geometric-guard", "default without geometric guard or tolerance"),
        ("default", "**default** (tolerance 0.05)"),
        ("laplace", "tangential Laplacian (meshsmooth --method laplace, 10 cycles)")]
peer_runs = [("angle", "CGAL angle smoothing, projected onto the input (10 iterations)"),
             ("relax", "CGAL tangential relaxation (10 iterations)"),
             ("tangential", "naive tangential Laplacian, never guarded (10 iterations)")]


def path(name):
    return os.path.join(work, name)


def exists(name):
    return os.path.exists(path(name))


def load(name):
    with open(path(name)) as f:
        return json.load(f)


def face_normals(name):  # one Newell normal per face of an OBJ file, in file order
    points, normals = [], []
    with open(path(name)) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "v":
                points.append([float(x) for x in w[1:4]])
            elif w and w[0] == "f":
                p = [points[int(x.split("/")[0]) - 1] for x in w[1:]]
                n = [0.0, 0.0, 0.0]
                for a, b in zip(p, p[1:] + p[:1]):
                    n[0] += a[1] * b[2] - a[2] * b[1]
                    n[1] += a[2] * b[0] - a[0] * b[2]
                    n[2] += a[0] * b[1] - a[1] * b[0]
                normals.append(n)
    return normals


def flipped(mesh, result):  # faces whose normal turned against the input's (same face order)
    return sum(1 for a, b in zip(face_normals(f"{mesh}.obj"), face_normals(result))
               if a[0] * b[0] + a[1] * b[1] + a[2] * b[2] <= 0)


def cpu_seconds(name):
    with open(path(name)) as f:
        return sum(float(x) for x in f.read().split()[-2:])


def ours(mesh, label):
    """(mean, min, flipped, error, report) of a meshsmooth run."""
    r = load(f"{mesh}.{label}.json")
    c = load(f"{mesh}.{label}.compare.json")
    a = r["after"]["quality"]
    return a["mean"], a["min"], flipped(mesh, f"{mesh}.{label}.obj"), c["hausdorff"]["relative"], r


def peer(mesh, label):
    a = load(f"{mesh}.cgal-{label}.stats.json")["quality"]
    c = load(f"{mesh}.cgal-{label}.compare.json")
    return (a["mean"], a["min"], flipped(mesh, f"{mesh}.cgal-{label}.obj"),
            c["hausdorff"]["relative"])


out = []
out.append("# Surface smoothing results (SSO-QEM, paper section 4)\n")
out.append("Produced by `scripts/surface-results` from real runs of `meshsmooth smooth` and "
           "`meshsmooth compare` (one thread); do not edit by hand. Quality: radius ratio for "
           "triangles, mean ratio for quads (`--metric auto`). Geometric error: two-sided "
           "Hausdorff distance between input and result divided by the input's mean edge length, "
           "as the paper's Table 3 and as `--max-deviation` bounds it. Flipped: elements whose "
           "normal turned against the input's. Time: wall seconds of the smoothing run (no I/O) "
           f"on a shared machine ({cores} cores, load average {load_average} when the runs "
           "ended); CPU: user + system seconds of the whole `meshsmooth smooth` process.\n")

# 1. Quality at equal shape: the default at each peer's own error.
out.append("## At equal shape: the default at each peer's geometric error\n")
out.append("Each peer's result is measured with `compare`; the default then runs with "
           "`--max-deviation` set to that error. *Dominates* means at least the peer's mean "
           "**and** min, no flipped element, at an error no larger than the peer's.\n")
out.append("| mesh | peer | peer mean / min / flipped / error | default at that error: mean / min "
           "/ flipped / error | dominates |")
out.append("|---|---|---|---|---|")
dominated, compared = 0, 0
for mesh, title in meshes:
    peer_list = [("laplace", "tangential Laplacian (meshsmooth)")]
    if peers and exists(f"{mesh}.cgal-angle.stats.json"):
        peer_list += [(label, desc.split(" (")[0]) for label, desc in peer_runs]
    for label, desc in peer_list:
        if label == "laplace":
            pm, pn, pf, pe, _ = ours(mesh, "laplace")
            ours_label = "at-laplace"
        else:
            pm, pn, pf, pe = peer(mesh, label)
            ours_label = f"at-{label}"
        m, n, f, e, _ = ours(mesh, ours_label)
        wins = m >= pm - 5e-4 and n >= pn - 5e-4 and f == 0 and e <= pe + 1e-6
        compared += 1
        dominated += wins
        out.append(f"| {title} | {desc} | {pm:.3f} / {pn:.3f} / {pf} / {pe:.4f} | "
                   f"{m:.3f} / {n:.3f} / {f} / {e:.4f} | {'yes' if wins else '**no**'} |")
out.append("")
out.append(f"The default dominates {dominated} of {compared} peer results (a tie within 0.0005 "
           "counts as reached).\n")

# 2. Every run.
out.append("## Every run\n")
out.append("| mesh | nodes / elements | run | mean quality | min quality | flipped | cycles | "
           "time (s) | CPU (s) | geometric error | pulled back |")
out.append("|---|---|---|---|---|---|---|---|---|---|---|")
for mesh, title in meshes:
    for label, desc in runs:
        m, n, f, e, r = ours(mesh, label)
        b = r["before"]
        tol = r.get("tolerance", {})
        pulled = tol.get("nodes_pulled_back", 0) if tol.get("ran") else "-"
        out.append(f"| {title} | {b['nodes']} / {b['elements']} | {desc} | "
                   f"{b['quality']['mean']:.3f} -> {m:.3f} | {b['quality']['min']:.3f} -> {n:.3f} | "
                   f"{f} | {r['run']['cycles_run']} | {r['run']['seconds']:.2f} | "
                   f"{cpu_seconds(f'{mesh}.{label}.cpu'):.2f} | {e:.4f} | {pulled} |")
    if peers and exists(f"{mesh}.cgal-angle.stats.json"):
        b = load(f"{mesh}.default.json")["before"]
        for label, desc in peer_runs:
            pm, pn, pf, pe = peer(mesh, label)
            out.append(f"| {title} | {b['nodes']} / {b['elements']} | {desc} | "
                       f"{b['quality']['mean']:.3f} -> {pm:.3f} | {b['quality']['min']:.3f} -> "
                       f"{pn:.3f} | {pf} | 10 | - | {cpu_seconds(f'{mesh}.cgal-{label}.cpu'):.2f} | "
                       f"{pe:.4f} | - |")
out.append("")
out.append("Pulled back: node moves the tolerance pass (core/surface/tolerance.h) undid, in part or "
           "whole, to bring compare's measure within `--max-deviation`.\n")

# 3. The curve.
out.append("## Quality against geometric error\n")
out.append("The default at `--max-deviation` " + ", ".join(tolerances) + " (one line per mesh, "
           "mean and min), with the peers as points: ![quality/error curves]"
           "(results-surface-curves.svg)\n")
out.append("| mesh | " + " | ".join(f"tol {t}: mean / min / error" for t in tolerances) + " |")
out.append("|---|" + "---|" * len(tolerances))
for mesh, title in meshes:
    cells = []
    for t in tolerances:
        m, n, f, e, _ = ours(mesh, f"tol-{t}")
        cells.append(f"{m:.3f} / {n:.3f} / {e:.3f}" + (f" ({f} flipped)" if f else ""))
    out.append(f"| {title} | " + " | ".join(cells) + " |")
out.append("")
if peers:
    out.append("CGAL rows: `scripts/peers/cgal_surface_peers.cpp` (Debian's CGAL), its own process "
               "per run, so no cycle time; CPU includes reading and writing; triangle meshes "
               "only.\n")
else:
    out.append("No CGAL rows: scripts/peers/cgal_surface_peers.cpp did not build here "
               "(libcgal-dev: scripts/setup results).\n")
out.append("The paper's Table 3 (its own bunny of 7,996 triangles and a dragon of 19,994, "
           "Xeon 2.67 GHz):\n")
out.append("| mesh | mean quality | time (s) | geometric error |")
out.append("|---|---|---|---|")
out.append("| Dragon | 0.58 -> 0.74 | 3.66 | 0.8696 |")
out.append("| Bunny | 0.63 -> 0.77 | 1.41 | 0.4022 |")
out.append("")

# The plot: one panel per mesh, error (log scale) across, quality up.
W, H, cols = 300, 220, 3
rows = (len(meshes) + cols - 1) // cols
svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W * cols}" height="{H * rows + 20}" '
       'font-family="sans-serif" font-size="10">',
       f'<rect width="{W * cols}" height="{H * rows + 20}" fill="white"/>']
colours = {"laplace": "#d62728", "angle": "#2ca02c", "relax": "#9467bd", "tangential": "#8c564b"}
import math
for k, (mesh, title) in enumerate(meshes):
    x0, y0 = (k % cols) * W + 45, (k // cols) * H + 20
    pw, ph = W - 60, H - 60
    lo, hi = math.log10(0.005), math.log10(1.0)
    pts = [ours(mesh, f"tol-{t}") for t in tolerances]
    others = [("laplace", ours(mesh, "laplace")[:4])]
    if peers and exists(f"{mesh}.cgal-angle.stats.json"):
        others += [(label, peer(mesh, label)) for label, _ in peer_runs]
    qlo = min([p[1] for p in pts] + [o[1][1] for o in others] + [0.0])
    qlo = max(0.0, math.floor(qlo * 10) / 10)

    def X(e):
        return x0 + pw * (math.log10(min(max(e, 0.005), 1.0)) - lo) / (hi - lo)

    def Y(q):
        return y0 + ph * (1 - (max(q, qlo) - qlo) / (1 - qlo))
    svg.append(f'<text x="{x0}" y="{y0 - 6}" font-weight="bold">{mesh}</text>')
    svg.append(f'<rect x="{x0}" y="{y0}" width="{pw}" height="{ph}" fill="none" stroke="#888"/>')
    for e in (0.01, 0.05, 0.1, 0.5, 1.0):
        svg.append(f'<line x1="{X(e):.1f}" y1="{y0 + ph}" x2="{X(e):.1f}" y2="{y0 + ph + 3}" '
                   'stroke="#888"/>')
        svg.append(f'<text x="{X(e):.1f}" y="{y0 + ph + 13}" text-anchor="middle">{e:g}</text>')
    for i in range(6):
        q = qlo + (1 - qlo) * i / 5
        svg.append(f'<text x="{x0 - 4}" y="{Y(q) + 3:.1f}" text-anchor="end">{q:.2f}</text>')
    svg.append(f'<text x="{x0 + pw / 2}" y="{y0 + ph + 26}" text-anchor="middle">geometric '
               'error (Hausdorff / mean edge)</text>')
    for idx, style in ((0, "#1f77b4"), (1, "#ff7f0e")):
        line = " ".join(f"{X(p[3]):.1f},{Y(p[idx]):.1f}" for p in pts)
        svg.append(f'<polyline points="{line}" fill="none" stroke="{style}" stroke-width="1.5"/>')
        for p in pts:
            svg.append(f'<circle cx="{X(p[3]):.1f}" cy="{Y(p[idx]):.1f}" r="2" fill="{style}"/>')
    for label, (m, n, f, e) in others:
        c = colours[label]
        svg.append(f'<rect x="{X(e) - 3:.1f}" y="{Y(m) - 3:.1f}" width="6" height="6" fill="{c}"/>')
        svg.append(f'<rect x="{X(e) - 3:.1f}" y="{Y(n) - 3:.1f}" width="6" height="6" fill="none" '
                   f'stroke="{c}"/>')
legend_y = H * rows + 12
items = [("#1f77b4", "default: mean"), ("#ff7f0e", "default: min"),
         ("#d62728", "tangential Laplacian"), ("#2ca02c", "CGAL angle"),
         ("#9467bd", "CGAL relaxation"), ("#8c564b", "naive tangential")]
for i, (c, text) in enumerate(items):
    svg.append(f'<rect x="{10 + 150 * i}" y="{legend_y - 8}" width="8" height="8" fill="{c}"/>')
    svg.append(f'<text x="{22 + 150 * i}" y="{legend_y}">{text} (filled: mean, open: min)</text>'
               if i == 2 else f'<text x="{22 + 150 * i}" y="{legend_y}">{text}</text>')
svg.append("</svg>")

for target, text in ((out_md, "\n".join(out) + "\n"), (out_svg, "\n".join(svg) + "\n")):
    tmp = target + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, target)
