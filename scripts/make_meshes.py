#!/usr/bin/python3
"""Writes the shipped machine meshes (binary STL, millimetres; the URDFs apply scale 0.001).

meshes/plate.stl     100 x 100 x 5 mm box, x, y in [-50, 50], z in [-5, 0] (top face at z = 0).
                     Every face is a conforming grid (20 x 20 on top and bottom, 20 x 1 on the
                     sides), so the mesh is closed and the top face has 800 triangles sharing
                     vertices (exercises vertex welding and adjacency).
meshes/cylinder.stl  radius 5 mm, length 100 mm, along z, centred; 48 facets; rim vertex k at
                     angle 2 pi k / 48 from +x (so it reaches exactly +-5 mm in x and y).
Run from anywhere: /usr/bin/python3 scripts/make_meshes.py
"""
import math
import pathlib
import struct

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent


def write_binary_stl(path, triangles):
    """triangles: list of 3x3 arrays (counter-clockwise seen from outside)."""
    with open(path, "wb") as f:
        f.write(b"stemsim machine mesh (mm)".ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        for tri in triangles:
            a, b, c = (np.asarray(p, dtype=float) for p in tri)
            n = np.cross(b - a, c - a)
            n = n / np.linalg.norm(n)
            f.write(struct.pack("<12fH", *n, *a, *b, *c, 0))


def grid_face(origin, u, v, nu, nv):
    """Triangles of the parallelogram origin + s u + t v, s, t in [0, 1], normal u x v."""
    tris = []
    for i in range(nu):
        for j in range(nv):
            p00 = origin + (i / nu) * u + (j / nv) * v
            p10 = origin + ((i + 1) / nu) * u + (j / nv) * v
            p11 = origin + ((i + 1) / nu) * u + ((j + 1) / nv) * v
            p01 = origin + (i / nu) * u + ((j + 1) / nv) * v
            tris += [(p00, p10, p11), (p00, p11, p01)]
    return tris


def plate(size_x=100.0, size_y=100.0, thickness=5.0, n=20):
    lo = np.array([-size_x / 2, -size_y / 2, -thickness])
    ex, ey, ez = np.array([size_x, 0, 0]), np.array([0, size_y, 0]), np.array([0, 0, thickness])
    tris = []
    tris += grid_face(lo + ez, ex, ey, n, n)              # top, +z
    tris += grid_face(lo, ey, ex, n, n)                   # bottom, -z
    tris += grid_face(lo, ex, ez, n, 1)                   # -y side
    tris += grid_face(lo + ey, ez, ex, 1, n)              # +y side
    tris += grid_face(lo, ez, ey, 1, n)                   # -x side
    tris += grid_face(lo + ex, ey, ez, n, 1)              # +x side
    return tris


def cylinder(radius=5.0, length=100.0, sides=48):
    h = length / 2
    rim = [(radius * math.cos(2 * math.pi * k / sides), radius * math.sin(2 * math.pi * k / sides))
           for k in range(sides)]
    tris = []
    for k in range(sides):
        (x0, y0), (x1, y1) = rim[k], rim[(k + 1) % sides]
        b0, b1 = np.array([x0, y0, -h]), np.array([x1, y1, -h])
        t0, t1 = np.array([x0, y0, h]), np.array([x1, y1, h])
        tris += [(b0, b1, t1), (b0, t1, t0)]
        tris.append((np.array([0, 0, h]), t0, t1))
        tris.append((np.array([0, 0, -h]), b1, b0))
    return tris


if __name__ == "__main__":
    out = ROOT / "meshes"
    out.mkdir(exist_ok=True)
    write_binary_stl(out / "plate.stl", plate())
    write_binary_stl(out / "cylinder.stl", cylinder())
    print("wrote", out / "plate.stl", "and", out / "cylinder.stl")
