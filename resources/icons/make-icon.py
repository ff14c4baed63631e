#!/usr/bin/env python3
"""Draws the HARLEY Studio icon (harley-studio.svg): a cambered airfoil in a triangulated field, on a rounded
square. Run from this folder; then render the PNG sizes with make-pngs.sh. Pure Python, no dependencies."""
import math

SIZE = 256
CHORD, LEAD_X, MID_Y, TILT = 176.0, 40.0, 140.0, math.radians(-9.0)


def naca4412(t):
    """Upper (t in [0, 1]) and lower surface points of a NACA 4412 section at the cosine station t."""
    x = 0.5 * (1.0 - math.cos(math.pi * t))
    m, p, th = 0.04, 0.4, 0.12
    yt = 5 * th * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3 - 0.1036 * x**4)
    if x < p:
        yc, dy = m / p**2 * (2 * p * x - x**2), 2 * m / p**2 * (p - x)
    else:
        yc, dy = m / (1 - p) ** 2 * ((1 - 2 * p) + 2 * p * x - x**2), 2 * m / (1 - p) ** 2 * (p - x)
    a = math.atan(dy)
    return (x - yt * math.sin(a), yc + yt * math.cos(a)), (x + yt * math.sin(a), yc - yt * math.cos(a))


def place(x, y):
    """Chord coordinates to icon pixels: scaled, tilted nose-up about the quarter chord, y down."""
    x, y = (x - 0.25) * CHORD, y * CHORD
    c, s = math.cos(TILT), math.sin(TILT)
    return LEAD_X + 0.25 * CHORD + c * x - s * y, MID_Y - (s * x + c * y)


# The surface, closed: trailing edge along the upper side to the nose and back along the lower side.
N = 14
upper = [naca4412(1.0 - i / N)[0] for i in range(N)]
lower = [naca4412(i / N)[1] for i in range(N)]
surface = [place(*p) for p in upper + lower]

cx = sum(p[0] for p in surface) / len(surface)
cy = sum(p[1] for p in surface) / len(surface)


def offset(points, d):
    """Each point moved `d` pixels along the outward normal of the closed polygon (clockwise on screen)."""
    out, n = [], len(points)
    for i, (x, y) in enumerate(points):
        (x0, y0), (x1, y1) = points[i - 1], points[(i + 1) % n]
        tx, ty = x1 - x0, y1 - y0
        t = math.hypot(tx, ty) or 1.0
        out.append((x - ty / t * d, y + tx / t * d))
    return out


def ellipse(points, a, b):
    """The points of an ellipse round the airfoil (tilted as it is), at the points' own angles."""
    c, s = math.cos(TILT), math.sin(TILT)
    out = []
    for x, y in points:
        u, v = c * (x - cx) - s * (cy - y), s * (x - cx) + c * (cy - y)
        th = math.atan2(v / b, u / a)
        u, v = a * math.cos(th), b * math.sin(th)
        out.append((cx + c * u + s * v, cy - (-s * u + c * v)))
    return out


def mix(p, q, w):
    return [(x0 + w * (x1 - x0), y0 + w * (y1 - y0)) for (x0, y0), (x1, y1) in zip(p, q)]


layers = [surface, offset(surface, 9.0), mix(offset(surface, 24.0), ellipse(surface, 112.0, 44.0), 0.5)]
outer = ellipse(surface, 150.0, 104.0)[::2]  # half as many points on the outer layer

triangles = []
for a, b in zip(layers, layers[1:]):
    n = len(a)
    for i in range(n):
        j = (i + 1) % n
        diag = i % 2 == 0  # alternate diagonals: a triangulation, not a quad grid
        triangles.append((a[i], b[i], b[j] if diag else a[j]))
        triangles.append((a[j], b[j], a[i]) if diag else (a[j], b[i], b[j]))
b, n = layers[-1], len(outer)
for k in range(n):
    i, j = 2 * k, (2 * k + 2) % len(b)
    mid = 2 * k + 1
    triangles.append((b[i], outer[k], b[mid]))
    triangles.append((b[mid], outer[k], outer[(k + 1) % n]))
    triangles.append((b[mid], outer[(k + 1) % n], b[j]))


def path(points):
    return "M" + " L".join(f"{x:.1f},{y:.1f}" for x, y in points) + " Z"


svg = [
    f'<svg xmlns="http://www.w3.org/2000/svg" width="{SIZE}" height="{SIZE}" viewBox="0 0 {SIZE} {SIZE}">',
    "  <title>HARLEY Studio</title>",
    "  <defs>",
    '    <linearGradient id="sky" x1="0" y1="0" x2="0" y2="1">',
    '      <stop offset="0" stop-color="#24527f"/>',
    '      <stop offset="1" stop-color="#0d2137"/>',
    "    </linearGradient>",
    '    <clipPath id="tile"><rect x="8" y="8" width="240" height="240" rx="44"/></clipPath>',
    "  </defs>",
    '  <rect x="8" y="8" width="240" height="240" rx="44" fill="url(#sky)"/>',
    '  <g clip-path="url(#tile)" fill="none" stroke="#8fd3ff" stroke-width="2.2" stroke-linejoin="round"'
    ' stroke-opacity="0.75">',
]
svg += [f'    <path d="{path(t)}"/>' for t in triangles]
svg += [
    "  </g>",
    f'  <path d="{path(surface)}" fill="#ffffff" stroke="#ffb347" stroke-width="5" stroke-linejoin="round"/>',
    "</svg>",
]
with open("harley-studio.svg", "w") as f:
    f.write("\n".join(svg) + "\n")
