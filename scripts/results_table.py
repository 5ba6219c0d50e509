#!/usr/bin/env python3
"""Tabulates the smooth reports written by scripts/results into docs/results.md (stdlib only)."""
import json
import os
import sys

work = sys.argv[1]
MESHES = [
    ("hard-plate", "Hard unstructured triangle plate with holes (`generate hard-plate --seed 1`), the analogue of the paper's Table 1",
     "Paper, Table 1 (7,229 nodes / 13,942 triangles, radius ratio): initial 0.77 / 0.002, Laplacian 0.95 / -0.860, GETMe 0.94 / 0.004, SSO 0.96 / 0.023."),
    ("curved-quad", "Quad mesh of a curved domain (`generate curved-quad --seed 1`), the analogue of the paper's Table 2",
     "Paper, Table 2 (1,089 nodes / 1,024 quads): initial 0.37 / 0.03, Laplacian 0.74 / 0.08, GETMe 0.73 / 0.11, SSO 0.74 / 0.10."),
    ("mixed", "Mixed triangle-to-octagon mesh (`generate mixed --size 5000 --target-mean 0.5 --seed 1`)", ""),
    ("tangled", "Tangled mixed mesh (`generate tangled --size 5700 --seed 1`)", ""),
    ("quad-grid", "Perturbed structured quad grid (`generate quad-grid --size 1024 --distortion 0.45 --seed 1`); optimum: the regular grid (1.0 / 1.0)", "Target: mean >= 0.99, min >= 0.95."),
    ("gmsh-plate-holes", "Gmsh triangles: a plate with three holes (`gmsh -2 assets/gmsh/plate-holes.geo`)", ""),
    ("gmsh-airfoil-box", "Gmsh mixed: a NACA 0012 airfoil in a box (`gmsh -2 assets/gmsh/airfoil-box.geo`, simple recombination: quads and triangles)", ""),
    ("gmsh-gear", "Gmsh quads: a 16-tooth gear with a bore (`gmsh -2 assets/gmsh/gear.geo`, full-quad recombination)", ""),
]
ROWS = [
    ("laplace", "Laplacian"),
    ("smart-laplace", "smart Laplacian"),
    ("getme", "GETMe (simultaneous + sequential)"),
    ("sso-paper", "SSO as in the paper (`--variant paper`)"),
    ("sso-default", "**SSO default pipeline**"),
    ("weights-quality-gain", "ablation: paper's quality-gain weights (eq. 7) instead of equal"),
    ("weights-one-minus-q", "ablation: (1-q) weights instead of equal"),
    ("stretch-1", "ablation: sigma 1 instead of 2"),
    ("lambda-mean-ratio", "ablation: lambda driven by mean ratio"),
    ("no-guard", "ablation: no guard (`--no-guard`)"),
    ("guard-full-reset", "ablation: guard resets fully (no halfway pull-back)"),
    ("no-polish", "ablation: no mean-raising polish"),
    ("no-node-search", "ablation: finish pass without single-node search"),
    ("no-relax", "ablation: finish pass without the small-step relaxation"),
    ("no-finish", "ablation: no finish pass (polish kept)"),
    ("no-finish-no-polish", "ablation: cycles only (no finish, no polish)"),
]


def fmt(x, nd=4):
    return "-" if x is None else f"{x:.{nd}f}"


out = []
out.append("# Results\n")
out.append("Produced by `scripts/results` (`make results`) from real runs of `meshsmooth smooth --report`; "
           "do not edit by hand. Quality: `auto` = radius ratio for triangles, mean ratio for every other "
           "element (the metric the smoother optimises and reports); triangle meshes also show the mean "
           "ratio. \"invalid\" = elements that are not strictly convex counter-clockwise. Cycles = "
           "simultaneous cycles run (the finish pass, polish and GETMe's sequential pass come on top); "
           "time = wall-clock seconds of the whole run, one thread, on the build machine (shared).\n")
out.append("Planar meshes here. Surface meshes (the paper's Table 3: quality before and after, "
           "geometric error, time) are in [results-surface.md](results-surface.md), written by "
           "`scripts/surface-results`, which `make results` runs too.\n")
for mesh, title, paper in MESHES:
    first = None
    rows = []
    for key, label in ROWS:
        path = os.path.join(work, f"{mesh}.{key}.json")
        if not os.path.exists(path):
            continue
        j = json.load(open(path))
        first = first or j
        a = j["after"]["quality"]
        mr = j["after_both_metrics"]["mean-ratio"]
        run = j["run"]
        note = ""
        if run["was_tangled"]:
            note = f"untangled at cycle {run['untangled_at_cycle']}" if run["untangled"] else "still tangled"
        rows.append(f"| {label} | {fmt(a['mean'])} | {fmt(a['min'])} | {a['invalid']} | {fmt(mr['mean'])} | "
                    f"{fmt(mr['min'])} | {run['cycles_run']} | {run['seconds']:.2f} | {note} |")
    if not first:
        continue
    b = first["before"]
    out.append(f"\n## {title}\n")
    out.append(f"{b['nodes']} nodes, {b['elements']} elements.{(' ' + paper) if paper else ''}\n")
    out.append("| method | mean (auto) | min (auto) | invalid | mean (mean ratio) | min (mean ratio) | cycles | time s | |")
    out.append("|---|---|---|---|---|---|---|---|---|")
    bq = b["quality"]
    bm = first["before_both_metrics"]["mean-ratio"]
    out.append(f"| initial | {fmt(bq['mean'])} | {fmt(bq['min'])} | {bq['invalid']} | {fmt(bm['mean'])} | {fmt(bm['min'])} | | | |")
    out.extend(rows)
    d = os.path.join(work, f"{mesh}.sso-default.json")
    lap = os.path.join(work, f"{mesh}.laplace.json")
    if os.path.exists(d) and os.path.exists(lap):
        gap = json.load(open(d))["after"]["quality"]["mean"] - json.load(open(lap))["after"]["quality"]["mean"]
        out.append(f"\nDefault mean minus the Laplacian's: {gap:+.4f}.")
    if os.path.exists(d):
        j = json.load(open(d))
        f = j["finish"]
        out.append(f"\nDefault pipeline: best cycle {j['run']['best_cycle']} ({j['run']['stop_reason']}); finish pass "
                   f"{f['accepted']} of {f['attempts']} moves kept ({f['sso_moves']} SSO blends, {f['node_moves']} node "
                   f"searches), relaxation {f['relax_accepted']} of {f['relax_steps']} steps kept, min "
                   f"{fmt(f['min_before'])} -> {fmt(f['min_after'])} over {j['run'].get('finish_rounds', 1)} round(s); polish mean "
                   f"{fmt(j['polish']['mean_before'])} -> {fmt(j['polish']['mean_after'])}.")
        if j["worst"]:
            out.append("Worst elements after smoothing:\n")
            for w in j["worst"][:3]:
                out.append(f"- {w['message']}")
print("\n".join(out))
