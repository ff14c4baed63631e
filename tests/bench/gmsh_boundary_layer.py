#!/usr/bin/python3
"""Gmsh 4.8's side of harley_bench_boundary_layer (issue 19): NACA 0012 with the closed trailing edge (the
same 401 points as the C++ bench: 200 cosine-spaced segments a side) in a far-field circle of radius 20
(64 segments) round (0.5, 0), and Gmsh's BoundaryLayer field on the airfoil: first height 4.465e-6
(Re 6e6, y+ 1), ratio 1.15, thickness of 30 layers, triangles (Quads 0), a fan at the trailing edge,
meshed with Frontal-Delaunay, one thread. The airfoil is given either as two splines through the points
(upper and lower surface) or as the 400 straight segments. Prints one line: cells, the wall and CPU
time of gmsh.model.mesh.generate(2), and the largest angle (max, 99th percentile) over the triangles
with all three corners within the layer's thickness of the airfoil (distance computed here, with numpy).

    gmsh_boundary_layer.py splines|segments [FIRST_HEIGHT]

Run it in a process of its own: with segments Gmsh 4.8 may crash, which the caller records.
"""
import math
import sys
import time

import gmsh
import numpy as np


def naca0012(n=200):
    def t(x):
        return 0.6 * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3 - 0.1036 * x**4)
    xs = [(1 - math.cos(math.pi * i / n)) / 2 for i in range(n + 1)]
    upper = [(x, t(x)) for x in reversed(xs)]  # trailing edge to leading edge
    lower = [(x, -t(x)) for x in xs[1:n]]      # leading edge to the trailing edge, not repeating it
    return upper + lower


def distance_to_polyline(p, pts):
    a = np.array(pts)
    b = np.roll(a, -1, axis=0)
    d = b - a
    len2 = (d * d).sum(1)
    best = np.full(len(p), np.inf)
    for s in range(0, len(p), 2048):
        q = p[s:s + 2048, None, :]
        t = np.clip(((q - a) * d).sum(2) / len2, 0.0, 1.0)
        foot = a + t[:, :, None] * d
        best[s:s + 2048] = np.sqrt(((q - foot) ** 2).sum(2)).min(1)
    return best


def main():
    mode = sys.argv[1]
    y0 = float(sys.argv[2]) if len(sys.argv) > 2 else 4.465e-6
    ratio, layers = 1.15, 30
    thickness = y0 * (ratio**layers - 1) / (ratio - 1)
    pts = naca0012()
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    gmsh.model.add("naca0012")
    geo = gmsh.model.geo
    h_wall = 0.005
    tags = [geo.addPoint(x, y, 0, h_wall) for x, y in pts]
    if mode == "splines":
        le = len(pts) // 2  # the leading edge (0, 0) is point 200
        upper = geo.addSpline(tags[0:le + 1])
        lower = geo.addSpline(tags[le:] + [tags[0]])
        wall = [upper, lower]
    else:
        wall = [geo.addLine(tags[k], tags[(k + 1) % len(tags)]) for k in range(len(tags))]
    airfoil = geo.addCurveLoop(wall)
    far = [geo.addPoint(0.5 + 20 * math.cos(2 * math.pi * k / 64), 20 * math.sin(2 * math.pi * k / 64), 0, 2.0)
           for k in range(64)]
    far_lines = [geo.addLine(far[k], far[(k + 1) % 64]) for k in range(64)]
    geo.addPlaneSurface([geo.addCurveLoop(far_lines), airfoil])
    geo.synchronize()
    f = gmsh.model.mesh.field.add("BoundaryLayer")
    gmsh.model.mesh.field.setNumbers(f, "CurvesList", wall)
    gmsh.model.mesh.field.setNumbers(f, "FanPointsList", [tags[0]])
    gmsh.model.mesh.field.setNumber(f, "hwall_n", y0)
    gmsh.model.mesh.field.setNumber(f, "ratio", ratio)
    gmsh.model.mesh.field.setNumber(f, "thickness", thickness)
    gmsh.model.mesh.field.setNumber(f, "hfar", h_wall)
    gmsh.model.mesh.field.setNumber(f, "Quads", 0)
    gmsh.model.mesh.field.setAsBoundaryLayer(f)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    wall_start, cpu_start = time.perf_counter(), time.process_time()
    gmsh.model.mesh.generate(2)
    wall_time, cpu_time = time.perf_counter() - wall_start, time.process_time() - cpu_start
    _, coords, _ = gmsh.model.mesh.getNodes()
    xy = coords.reshape(-1, 3)[:, :2]
    node_tags, _, _ = gmsh.model.mesh.getNodes()
    index = {int(t): k for k, t in enumerate(node_tags)}
    types, _, nodes = gmsh.model.mesh.getElements(2)
    tri = np.array([index[int(t)] for t in nodes[list(types).index(2)]]).reshape(-1, 3)
    near = distance_to_polyline(xy, pts) <= thickness * 1.0001
    layer = tri[near[tri].all(1)]
    p = xy[layer]
    largest = np.zeros(len(layer))
    for k in range(3):
        u, v = p[:, (k + 1) % 3] - p[:, k], p[:, (k + 2) % 3] - p[:, k]
        c = (u * v).sum(1) / np.sqrt((u * u).sum(1) * (v * v).sum(1))
        largest = np.maximum(largest, np.degrees(np.arccos(np.clip(c, -1, 1))))
    print("gmsh 4.8 %s: %d triangles in %.3f s (CPU %.3f s), layer %d triangles, largest angle %.1f "
          "(99th percentile %.1f)" % (mode, len(tri), wall_time, cpu_time, len(layer), largest.max(),
                                      np.percentile(largest, 99)))
    gmsh.finalize()


if __name__ == "__main__":
    main()
