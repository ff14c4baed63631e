#!/usr/bin/python3
"""The solver formats read by the real programs (issue 18): Gmsh 4.8 (python3-gmsh) opens every .msh that
`harley -o` writes, 4.1 and 2.2, and finds the same nodes, triangles and lines as the HARLEY grid of the same
run and the markers as physical groups, each with the edges the .su2 gives it; meshio (python3-meshio) reads
the .su2 and the .mesh with the same counts; and a mesh Gmsh itself makes, saved in both versions, is read
by `harley -i` with Gmsh's counts and physical names. Fails (never skips) when a program is missing: .ci/deps
installs them.

usage: solver_formats_programs.py HARLEY EXAMPLES_DIR SCRATCH_DIR
"""
import os
import shutil
import subprocess
import sys

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


try:
    import gmsh
    import meshio
except ImportError as e:  # a missing program is a failure: .ci/deps installs python3-gmsh and python3-meshio
    sys.exit(f"FAIL: {e} (install python3-gmsh and python3-meshio: .ci/deps)")

harley, examples, scratch = sys.argv[1:4]
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)


def run(*args):
    r = subprocess.run([harley, *args], cwd=scratch, stdin=subprocess.DEVNULL, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"FAIL: harley {' '.join(args)} exited {r.returncode}:\n{r.stdout}{r.stderr}")
    return r.stdout


def grid_counts(path):
    """n_cells, n_edges, n_b_edges, n_points of a HARLEY grid (formats.md section 2, its first record)."""
    with open(path) as f:
        return [int(w) for w in f.readline().split()[:4]]


def su2_markers(path):
    """[(tag, number of edges)] of an .su2 file, in order."""
    markers, lines = [], open(path).read().splitlines()
    for k, line in enumerate(lines):
        if line.startswith("MARKER_TAG="):
            markers.append((line.split("=", 1)[1].strip(), int(lines[k + 1].split("=", 1)[1])))
    return markers


def gmsh_view(path):
    """nodes, triangles, lines, and {physical curve name: its line elements}, as Gmsh reads the file."""
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(path)
    nodes = len(gmsh.model.mesh.getNodes()[0])
    triangles = len(gmsh.model.mesh.getElementsByType(2)[0])
    lines = len(gmsh.model.mesh.getElementsByType(1)[0])
    groups, surfaces = {}, []
    for dim, tag in gmsh.model.getPhysicalGroups():
        name = gmsh.model.getPhysicalName(dim, tag)
        if dim == 2:
            surfaces.append(name)
            continue
        count = 0
        for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
            types, tags, _ = gmsh.model.mesh.getElements(dim, entity)
            count += sum(len(t) for t in tags)
        groups[name] = count
    gmsh.finalize()
    return nodes, triangles, lines, groups, surfaces


cases = {
    "airfoil": (os.path.join(examples, "case2.input"), ["--marker", "1:wall:wall", "--marker", "2:farfield:farfield"]),
    "three": (os.path.join(examples, "case3.input"),
              ["--marker", "1:slat:wall", "--marker", "2:main:wall", "--marker", "3:flap:wall",
               "--marker", "4:far:farfield", "--max-ar", "0", "--max-cells", "4000"]),
}
for name, (source, flags) in cases.items():
    run("-i", source, *flags, "-o", f"{name}.grid", "-o", f"{name}.su2", "-o", f"{name}.msh", "-o", f"{name}.mesh")
    run("-i", f"{name}.su2", "--msh-version", "2.2", "-o", f"{name}_22.msh")
    cells, _, boundary, points = grid_counts(os.path.join(scratch, f"{name}.grid"))
    markers = su2_markers(os.path.join(scratch, f"{name}.su2"))
    check(sum(n for _, n in markers) == boundary, f"{name}.su2: the markers' edges are the grid's {boundary}")
    for msh in (f"{name}.msh", f"{name}_22.msh"):
        nodes, triangles, lines, groups, surfaces = gmsh_view(os.path.join(scratch, msh))
        check((nodes, triangles, lines) == (points, cells, boundary),
              f"{msh}: Gmsh finds {nodes} nodes, {triangles} triangles, {lines} lines; the grid has "
              f"{points}, {cells}, {boundary}")
        check(groups == dict(markers), f"{msh}: Gmsh's physical curves {groups}, the markers {markers}")
        check(surfaces == ["domain"], f"{msh}: one physical surface 'domain', not {surfaces}")
    for f in (f"{name}.su2", f"{name}.mesh"):
        m = meshio.read(os.path.join(scratch, f))
        found = {c.type: len(c.data) for c in m.cells}
        check(len(m.points) == points and found == {"triangle": cells, "line": boundary},
              f"{f}: meshio finds {len(m.points)} points and {found}; the grid has {points}, {cells}, {boundary}")
    print(f"{name}: {points} points, {cells} triangles, {boundary} boundary edges, markers {markers}: "
          "read alike by Gmsh (4.1, 2.2) and meshio (.su2, .mesh)")

# A mesh Gmsh makes: a rectangle with a circular hole, physical curves "outer" and "hole".
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.model.add("plate")
occ = gmsh.model.occ
occ.cut([(2, occ.addRectangle(0, 0, 0, 4, 2))], [(2, occ.addDisk(2, 1, 0, 0.5, 0.5))])
occ.synchronize()
outer, hole = [], []
for _, tag in gmsh.model.getEntities(1):
    box = gmsh.model.getBoundingBox(1, tag)
    (hole if box[0] > 1 and box[3] < 3 else outer).append(tag)  # the hole's curves lie in 1.5 <= x <= 2.5
gmsh.model.setPhysicalName(1, gmsh.model.addPhysicalGroup(1, outer), "outer")
gmsh.model.setPhysicalName(1, gmsh.model.addPhysicalGroup(1, hole), "hole")
gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, [t for _, t in gmsh.model.getEntities(2)]), "plate")
gmsh.option.setNumber("Mesh.MeshSizeMax", 0.2)
gmsh.model.mesh.generate(2)
for version in ("4.1", "2.2"):
    gmsh.option.setNumber("Mesh.MshFileVersion", float(version))
    gmsh.write(os.path.join(scratch, f"plate_{version}.msh"))
triangles = len(gmsh.model.mesh.getElementsByType(2)[0])
lines = len(gmsh.model.mesh.getElementsByType(1)[0])
gmsh.finalize()
for version in ("4.1", "2.2"):
    # The outer boundary is four Gmsh curves in one physical group: one closed curve, one marker.
    run("-i", f"plate_{version}.msh", "-o", f"plate_{version}.su2", "-o", f"plate_{version}.grid")
    cells, _, boundary, _ = grid_counts(os.path.join(scratch, f"plate_{version}.grid"))
    check((cells, boundary) == (triangles, lines),
          f"plate_{version}.msh: harley reads {cells} triangles and {boundary} boundary edges, Gmsh made "
          f"{triangles} and {lines}")
    names = [t for t, _ in su2_markers(os.path.join(scratch, f"plate_{version}.su2"))]
    check(names == ["hole", "outer"], f"plate_{version}.msh: markers {names}, expected the hole then the outer")
print(f"plate: Gmsh's {triangles} triangles and {lines} lines read by harley from MSH 4.1 and 2.2")

if failures:
    sys.exit(f"{len(failures)} checks failed")
print("all checks passed")
