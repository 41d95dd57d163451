#!/usr/bin/python3
"""Writes centerline_default.csv: urosim's stand-in for the thesis's CT-derived centre line.

The thesis took its centre line from one patient's CT model in Mimics (4.2.1, Figs 4.3-4.5) and did
not publish it. This is a smooth planar S-curve in the y-z plane that fits the thesis's fluid box
of 0.5 x 4 x 22.5 cm (4.3), taken as x in [-0.25, 0.25], y in [-2, 2], z in [0, 22.5]:

  z from Z0 = 0 to Z1 = 22.5 (the box's end faces), a straight lead-in and lead-out of STRAIGHT cm
  at each end, and between them y = A (sin(2 pi xi) - sin(4 pi xi) / 2), xi in [0, 1] along z,

whose slope and curvature vanish at both ends (so the straight parts join it with continuous
curvature), and the line starts and ends on the box's end faces, meeting them at right angles: the
fluid's inlet and outlet are then the lumen's open ends. The amplitude A is solved so that the
length is LENGTH = 23.0 cm, which is the S of 1.5 <= z <= 21 cm that earlier versions solved for
21 cm, extended straight by 1 cm at each end to reach the faces.

The thesis's ureter is about 21 cm long (Eq 5.41; the cropped CT model was 19.95 cm, 4.2.1): a line
that spans the 22.5 cm box end to end cannot be shorter than 22.5 cm, so this approximation is 2 cm
(10%) longer than the thesis's ureter, and a 0.7 cm mesh of it has 34 rings where the thesis's
Mesh 4 has 31. One point every DZ cm of z. Run: /usr/bin/python3 make_centerline_default.py
"""
import math
import os

Z0, Z1 = 0.0, 22.5      # cm: the box's end faces
STRAIGHT = 1.5          # cm of straight line at each end (four or more collinear points)
LENGTH = 23.0           # cm: spans the box (the thesis's ureter is about 21 cm, Eq 5.41)
DZ = 0.1                # cm between points along z
WALL = 0.25             # cm, the default outer radius: the wall must stay in |y| <= 2


def curve_y(z, a):
    lo, hi = Z0 + STRAIGHT, Z1 - STRAIGHT
    if z <= lo or z >= hi:
        return 0.0
    xi = (z - lo) / (hi - lo)
    return a * (math.sin(2 * math.pi * xi) - 0.5 * math.sin(4 * math.pi * xi))


def slope(z, a):
    lo, hi = Z0 + STRAIGHT, Z1 - STRAIGHT
    if z <= lo or z >= hi:
        return 0.0
    xi = (z - lo) / (hi - lo)
    w = 2 * math.pi / (hi - lo)
    return a * w * (math.cos(2 * math.pi * xi) - math.cos(4 * math.pi * xi))


def length(a, n=200000):
    # Simpson's rule on sqrt(1 + y'^2): smooth, so n = 2e5 is exact to round-off.
    h = (Z1 - Z0) / n
    total = 0.0
    for i in range(n + 1):
        w = 1 if i in (0, n) else (4 if i % 2 else 2)
        total += w * math.sqrt(1 + slope(Z0 + i * h, a) ** 2)
    return total * h / 3


def main():
    lo, hi = 0.0, 2.0
    for _ in range(60):  # bisection: the length grows with the amplitude
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if length(mid) < LENGTH else (lo, mid)
    a = 0.5 * (lo + hi)
    count = int(round((Z1 - Z0) / DZ))
    zs = [Z0 + (Z1 - Z0) * i / count for i in range(count + 1)]
    ys = [curve_y(z, a) for z in zs]
    # Curvature of a graph y(z): |y''| / (1 + y'^2)^1.5, by central differences.
    kmax, e = 0.0, 1e-4
    for i in range(2001):
        z = Z0 + STRAIGHT + (Z1 - Z0 - 2 * STRAIGHT) * i / 2000
        y2 = (curve_y(z + e, a) - 2 * curve_y(z, a) + curve_y(z - e, a)) / e**2
        kmax = max(kmax, abs(y2) / (1 + slope(z, a) ** 2) ** 1.5)
    ymax = max(abs(y) for y in ys)
    assert ymax + WALL < 2.0
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "centerline_default.csv")
    with open(out, "w") as f:
        f.write(
            "# urosim's default ureter centre line (x, y, z in cm; one point per line).\n"
            "# An APPROXIMATION of the thesis's CT-derived centre line (4.2.1, Figs 4.3-4.5: one\n"
            "# patient's CT model in Mimics, not published): a smooth planar S-curve in the y-z plane,\n"
            f"# y = A (sin(2 pi xi) - sin(4 pi xi) / 2) with A = {a:.6f} cm between straight ends of\n"
            f"# {STRAIGHT} cm, z from {Z0} to {Z1} cm, made by make_centerline_default.py.\n"
            f"# Length {LENGTH} cm: it spans the thesis's fluid box (4.3), taken as x in [-0.25, 0.25],\n"
            "# y in [-2, 2], z in [0, 22.5] cm, from end face to end face, meeting both at right angles\n"
            "# (tangent +z, straight for the first and last 1.5 cm). The thesis's ureter is about 21 cm\n"
            "# (Eq 5.41; the cropped CT model 19.95 cm): this approximation is 2 cm longer so that it\n"
            f"# spans the box. |y| <= {ymax:.4f} cm (the 0.25 cm wall stays in |y| <= 2); tightest bend\n"
            f"# radius {1 / kmax:.3f} cm.\n"
        )
        for z, y in zip(zs, ys):
            f.write(f"0, {y:.12f}, {z:.12f}\n")
    print(f"A = {a:.6f} cm, {len(zs)} points, |y| <= {ymax:.4f} cm, min bend radius {1 / kmax:.3f} cm")


if __name__ == "__main__":
    main()
