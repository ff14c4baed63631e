#!/usr/bin/python3
"""Gmsh 4.8's side of harley_bench_size_field (issue 19): the NLR 7301 main element and flap (as 400-odd
straight segments each, the way a HARLEY file gives a curve) in a far-field circle of radius 10 (80
segments), a Threshold field on a Distance field to both elements (SizeMin 0.01 within DistMin 0.1,
SizeMax 0.5 beyond DistMax 2), sizes from the boundary, points and curvature off, meshed with
Frontal-Delaunay (6) and Delaunay (5), one thread. Prints, per algorithm: cells, time of
gmsh.model.mesh.generate(2) (wall and this process's CPU),
the share of edges within [0.7, 1.4] of the Threshold size at their midpoint (the distance to the elements'
segments computed here exactly, with numpy), and the smallest and largest angles.

    gmsh_size_field.py MAIN.dat FLAP.dat [SCALE]   (SCALE multiplies both sizes, as the C++ bench does)
"""
import math
import sys
import time

import gmsh
import numpy as np


def read_airfoil(path):
    pts = []
    with open(path) as f:
        next(f)
        for line in f:
            x, y = map(float, line.split()[:2])
            pts.append((x, y))
    if pts[0] == pts[-1]:
        pts.pop()
    return pts


def circle(cx, cy, r, n):
    return [(cx + r * math.cos(2 * math.pi * k / n), cy + r * math.sin(2 * math.pi * k / n)) for k in range(n)]


def add_loop(pts):
    tags = [gmsh.model.geo.addPoint(x, y, 0) for x, y in pts]
    lines = [gmsh.model.geo.addLine(tags[k], tags[(k + 1) % len(tags)]) for k in range(len(tags))]
    return gmsh.model.geo.addCurveLoop(lines), lines


def distance_to_segments(p, segs):
    """Exact distance from each point of p (n x 2) to the nearest of segs (m x 4)."""
    a, b = segs[:, 0:2], segs[:, 2:4]
    d = b - a
    len2 = (d * d).sum(1)
    best = np.full(len(p), np.inf)
    for start in range(0, len(p), 2048):
        q = p[start:start + 2048, None, :]
        t = np.clip(((q - a) * d).sum(2) / len2, 0.0, 1.0)
        foot = a + t[:, :, None] * d
        best[start:start + 2048] = np.sqrt(((q - foot) ** 2).sum(2)).min(1)
    return best


def run(algorithm, main, flap, scale):
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.model.add("nlr7301")
    far, _ = add_loop(circle(0.5, 0.0, 10.0, 80))
    m, main_lines = add_loop(main)
    f, flap_lines = add_loop(flap)
    gmsh.model.geo.addPlaneSurface([far, m, f])
    gmsh.model.geo.synchronize()
    dist = gmsh.model.mesh.field.add("Distance")
    gmsh.model.mesh.field.setNumbers(dist, "CurvesList", main_lines + flap_lines)
    gmsh.model.mesh.field.setNumber(dist, "NumPointsPerCurve", 20)
    thr = gmsh.model.mesh.field.add("Threshold")
    gmsh.model.mesh.field.setNumber(thr, "InField", dist)
    gmsh.model.mesh.field.setNumber(thr, "SizeMin", 0.01 * scale)
    gmsh.model.mesh.field.setNumber(thr, "SizeMax", 0.5 * scale)
    gmsh.model.mesh.field.setNumber(thr, "DistMin", 0.1)
    gmsh.model.mesh.field.setNumber(thr, "DistMax", 2.0)
    gmsh.model.mesh.field.setAsBackgroundMesh(thr)
    gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
    gmsh.option.setNumber("Mesh.Algorithm", algorithm)
    gmsh.option.setNumber("General.NumThreads", 1)
    t0, c0 = time.perf_counter(), time.process_time()
    gmsh.model.mesh.generate(2)
    seconds, cpu = time.perf_counter() - t0, time.process_time() - c0
    node_tags, coords, _ = gmsh.model.mesh.getNodes()
    xy = coords.reshape(-1, 3)[:, :2]
    index = {int(t): k for k, t in enumerate(node_tags)}
    types, _, elem_nodes = gmsh.model.mesh.getElements(2)
    tri = np.array([index[int(t)] for t in elem_nodes[list(types).index(2)]]).reshape(-1, 3)
    gmsh.finalize()

    edges = np.sort(np.vstack([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1)
    edges = np.unique(edges, axis=0)
    mid = (xy[edges[:, 0]] + xy[edges[:, 1]]) / 2
    length = np.linalg.norm(xy[edges[:, 1]] - xy[edges[:, 0]], axis=1)
    segs = []
    for curve in (main, flap):
        for k in range(len(curve)):
            segs.append(curve[k] + curve[(k + 1) % len(curve)])
    d = distance_to_segments(mid, np.array(segs))
    lo, hi = 0.01 * scale, 0.5 * scale
    h = np.where(d <= 0.1, lo, np.where(d >= 2.0, hi, lo + (hi - lo) * (d - 0.1) / 1.9))
    ratio = length / h
    share = np.mean((ratio >= 0.7) & (ratio <= 1.4))
    p = xy[tri]
    sides = np.stack([np.linalg.norm(p[:, 1] - p[:, 2], axis=1), np.linalg.norm(p[:, 2] - p[:, 0], axis=1),
                      np.linalg.norm(p[:, 0] - p[:, 1], axis=1)], axis=1)
    angles = []
    for i in range(3):
        a, b, c = sides[:, i], sides[:, (i + 1) % 3], sides[:, (i + 2) % 3]
        angles.append(np.degrees(np.arccos(np.clip((b * b + c * c - a * a) / (2 * b * c), -1, 1))))
    angles = np.stack(angles, axis=1)
    # Neighbouring cells (sharing an edge): their longest edges' ratio against the grading ratio plus 10%,
    # as ours are measured (the Threshold has no grading of its own: 1.2 is ours).
    longest = sides.max(axis=1)
    cell_edges = np.sort(np.vstack([tri[:, [1, 2]], tri[:, [2, 0]], tri[:, [0, 1]]]), axis=1)
    owner = np.tile(np.arange(len(tri)), 3)
    order = np.lexsort((cell_edges[:, 1], cell_edges[:, 0]))
    cell_edges, owner = cell_edges[order], owner[order]
    same = np.all(cell_edges[1:] == cell_edges[:-1], axis=1)
    a, b = longest[owner[:-1][same]], longest[owner[1:][same]]
    pair = np.maximum(a, b) / np.minimum(a, b)
    name = {5: "Delaunay", 6: "Frontal-Delaunay"}[algorithm]
    print(f"Gmsh 4.8 {name:16s} scale {scale:.4f}: {len(tri)} cells in {seconds:.3f} s (CPU {cpu:.3f} s), "
          f"{100 * share:.1f}% of edges in [0.7, 1.4] h, smallest angle {angles.min():.2f}, "
          f"largest {angles.max():.2f}; neighbouring cells within 1.32: {100 * np.mean(pair <= 1.32):.2f}%, "
          f"within 1.8: {100 * np.mean(pair <= 1.8):.2f}%, worst {pair.max():.3f}")
    sys.stdout.flush()


if __name__ == "__main__":
    main, flap = read_airfoil(sys.argv[1]), read_airfoil(sys.argv[2])
    scale = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
    for algorithm in (6, 5):
        run(algorithm, main, flap, scale)
