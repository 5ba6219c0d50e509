#!/usr/bin/env python3
"""Converts the 2D elements (triangles, quads) of a Gmsh MSH 2.2 ASCII file to an OBJ surface
oriented consistently and outward (largest signed volume positive), for scripts/surface-results.
Gmsh orients each CAD face by its own parametrisation, which meshsmooth refuses as inconsistent.
Usage: msh_surface_to_obj.py IN.msh OUT.obj
"""
import sys
from collections import defaultdict, deque

lines = open(sys.argv[1]).read().split("\n")
i = lines.index("$Nodes")
n = int(lines[i + 1])
ids, points = {}, []
for k in range(n):
    w = lines[i + 2 + k].split()
    ids[int(w[0])] = len(points)
    points.append([float(x) for x in w[1:4]])
i = lines.index("$Elements")
faces = []
for k in range(int(lines[i + 1])):
    w = [int(x) for x in lines[i + 2 + k].split()]
    kind, tags = w[1], w[2]
    if kind in (2, 3):  # 3-node triangle, 4-node quad
        faces.append([ids[x] for x in w[3 + tags:]])
used = sorted({v for f in faces for v in f})
# Orient: a breadth-first walk flips a face whose shared edge runs the same way as its neighbour's.
edge_faces = defaultdict(list)
for fi, f in enumerate(faces):
    for a, b in zip(f, f[1:] + f[:1]):
        edge_faces[(min(a, b), max(a, b))].append(fi)
done = [False] * len(faces)
for seed in range(len(faces)):
    if done[seed]:
        continue
    done[seed] = True
    queue = deque([seed])
    while queue:
        fi = queue.popleft()
        f = faces[fi]
        for a, b in zip(f, f[1:] + f[:1]):
            for g in edge_faces[(min(a, b), max(a, b))]:
                if g == fi or done[g]:
                    continue
                h = faces[g]
                same = any((p, q) == (a, b) for p, q in zip(h, h[1:] + h[:1]))
                if same:
                    h.reverse()
                done[g] = True
                queue.append(g)
volume = 0.0
for f in faces:
    p0 = points[f[0]]
    for j in range(1, len(f) - 1):
        p1, p2 = points[f[j]], points[f[j + 1]]
        volume += (p0[0] * (p1[1] * p2[2] - p1[2] * p2[1]) - p0[1] * (p1[0] * p2[2] - p1[2] * p2[0])
                   + p0[2] * (p1[0] * p2[1] - p1[1] * p2[0]))
if volume < 0:
    for f in faces:
        f.reverse()
index = {v: k + 1 for k, v in enumerate(used)}
with open(sys.argv[2], "w") as out:
    for v in used:
        out.write("v %.17g %.17g %.17g\n" % tuple(points[v]))
    for f in faces:
        out.write("f " + " ".join(str(index[v]) for v in f) + "\n")
