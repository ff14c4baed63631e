#!/usr/bin/env python3
"""Writes the bundled Case 2 and Case 3 inputs from the public NLR 7301 geometry (tests/data/nlr7301,
MIT licence, mranneberg/viiflow-examples). Run from the repository root: python3 examples/make-examples.py

case2.input: the NLR 7301 main element in a far-field circle, with interior points in layers that grow
             away from the airfoil (prescribed points clustered towards it, as in the manual's Case 2).
case3.input: a three-element high-lift configuration -- a leading-edge slat (a NACA 4-digit section made
             here, scaled and placed ahead of the main element), the NLR 7301 main element and flap -- and a
             far-field circle: four curves, the outer one last, as in the manual's Case 3.
"""
import math
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "tests", "data", "nlr7301")


def read_airfoil(name):
    with open(os.path.join(DATA, name)) as f:
        next(f)
        pts = [tuple(map(float, line.split())) for line in f if line.strip()]
    if pts[0] == pts[-1]:
        pts.pop()
    return pts


def naca4(m, p, t, n):
    """A closed NACA 4-digit section with n points per side (upper from the trailing edge, then lower)."""
    upper, lower = [], []
    for k in range(n + 1):
        x = 0.5 * (1 - math.cos(math.pi * k / n))
        yt = 5 * t * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3 - 0.1036 * x**4)
        yc = m / p**2 * (2 * p * x - x * x) if x < p else m / (1 - p) ** 2 * (1 - 2 * p + 2 * p * x - x * x)
        upper.append((x, yc + yt))
        lower.append((x, yc - yt))
    pts = list(reversed(upper)) + lower[1:-1]
    return pts


def circle(cx, cy, r, n):
    return [(cx + r * math.cos(2 * math.pi * k / n), cy + r * math.sin(2 * math.pi * k / n)) for k in range(n)]


def layers(curve, first, growth, count):
    """Points offset along each vertex's outward normal, at distances first * growth^k."""
    n = len(curve)
    area = sum(curve[k][0] * curve[(k + 1) % n][1] - curve[(k + 1) % n][0] * curve[k][1] for k in range(n))
    sign = 1.0 if area > 0 else -1.0  # outward is to the right of a counter-clockwise curve
    out = []
    for i in range(n):
        (x0, y0), (x1, y1) = curve[i - 1], curve[(i + 1) % n]
        tx, ty = x1 - x0, y1 - y0
        norm = math.hypot(tx, ty)
        nx, ny = sign * ty / norm, -sign * tx / norm
        d = first
        for _ in range(count):
            out.append((curve[i][0] + d * nx, curve[i][1] + d * ny))
            d *= growth
    return out


def write(path, curves, interior, comment):
    with open(path, "w") as f:
        for line in comment.strip().splitlines():
            f.write("! " + line + "\n")
        f.write(f"{len(curves)}          ! number of boundary curves, the outer one last\n")
        for k, c in enumerate(curves):
            f.write(f"{len(c)}          ! points in curve {k + 1}\n")
            for x, y in c:
                f.write(f"{x:.10f} {y:.10f}\n")
        if interior:
            f.write(f"{len(interior)}          ! interior points\n")
            for x, y in interior:
                f.write(f"{x:.10f} {y:.10f}\n")


main = read_airfoil("NLR7301-main.dat")
flap = read_airfoil("NLR7301-flap.dat")
far = circle(0.5, 0.0, 10.0, 80)

write(os.path.join(ROOT, "examples", "case2.input"), [main, far], layers(main, 0.002, 1.25, 22),
      "HARLEY Studio example, manual Case 2: constrained triangulation with prescribed interior points.\n"
      "NLR 7301 main element (mranneberg/viiflow-examples, MIT licence) in a far-field circle of radius 10;\n"
      "interior points in 22 layers off the airfoil, growing by 1.25 from 0.002. Made by make-examples.py.")

slat = [(-0.12 + 0.14 * math.cos(-0.5) * x - 0.14 * math.sin(-0.5) * y,
         -0.03 + 0.14 * math.sin(-0.5) * x + 0.14 * math.cos(-0.5) * y) for x, y in naca4(0.04, 0.4, 0.12, 40)]
write(os.path.join(ROOT, "examples", "case3.input"), [slat, main, flap, far], [],
      "HARLEY Studio example, manual Case 3: Steiner triangulation of a three-element airfoil.\n"
      "Curve 1: a slat (NACA 4412 section, chord 0.14, made here); curves 2 and 3: the NLR 7301 main element\n"
      "and flap (mranneberg/viiflow-examples, MIT licence); curve 4: a far-field circle of radius 10.\n"
      "Made by make-examples.py.")
print("wrote examples/case2.input and examples/case3.input")
