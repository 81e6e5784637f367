#!/usr/bin/python3
"""Writes the shipped machine meshes (binary STL, millimetres; the URDFs apply scale 0.001).

meshes/plate.stl     100 x 100 x 5 mm box, x, y in [-50, 50], z in [-5, 0] (top face at z = 0).
                     Every face is a conforming grid (20 x 20 on top and bottom, 20 x 1 on the
                     sides), so the mesh is closed and the top face has 800 triangles sharing
                     vertices (exercises vertex welding and adjacency).
meshes/cylinder.stl  radius 5 mm, length 100 mm, along z, centred; 48 facets; rim vertex k at
                     angle 2 pi k / 48 from +x (so it reaches exactly +-5 mm in x and y).
meshes/bulk-box.stl  open-top container (machines/bulk-box): inside 120 x 120 mm, x, y in
                     [-60, 60], floor top at z = 0, inner walls up to z = 150; walls and floor
                     10 mm thick. One closed (concave) solid: outer box minus the cavity, the rim
                     at z = 300 closing it. Each face is a 4 x 4 grid (the floor 8 x 8).
meshes/bulk-plate.stl  pressing plate 218 x 218 x 10 mm, x, y in [-109, 109], z in [0, 10]
                     (bottom face, the pressing face, at z = 0), faces 8 x 8 / 8 x 1 grids.
meshes/baler-plunger.stl  square-baler plunger (machines/square-baler): 10 x 88 x 113 mm, x in
                     [-10, 0] (pressing face, normal +x, at x = 0), y in [-44, 44], z in
                     [-56.5, 56.5]; faces 1 x 8 x 8 grids.
meshes/baler-rail.stl  tension rail: a flat bar 199 x 88 x 10 mm, x in [1, 200] (1 mm behind its
                     hinge at the link frame's origin), y in [-44, 44], z in [0, 10] (the
                     pressing face at z = 0); faces 8 x 8 / 8 x 1 / 1 x 8 grids.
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


def open_box(inner=120.0, height=150.0, wall=10.0, n=4):
    """Closed solid of a container open at the top (outward normals, counter-clockwise).
    Conforming grids: every face is n x n, the rim joins the outer and inner outlines (4 n
    points each, corners on corners), so every edge is shared by exactly two triangles."""
    a, b = inner / 2, inner / 2 + wall
    ex, ey, ez = np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), np.array([0, 0, 1.0])
    z0, z1 = -wall, height
    h = (z1 - z0) * ez
    tris = []
    tris += grid_face(np.array([-b, -b, z0]), 2 * b * ey, 2 * b * ex, n, n)   # outer bottom, -z
    tris += grid_face(np.array([-b, -b, z0]), 2 * b * ex, h, n, n)            # outer -y
    tris += grid_face(np.array([-b, b, z0]), h, 2 * b * ex, n, n)             # outer +y
    tris += grid_face(np.array([-b, -b, z0]), h, 2 * b * ey, n, n)            # outer -x
    tris += grid_face(np.array([b, -b, z0]), 2 * b * ey, h, n, n)             # outer +x
    iz = height * ez
    tris += grid_face(np.array([-a, -a, 0]), iz, 2 * a * ex, n, n)   # inner -y wall, normal +y
    tris += grid_face(np.array([-a, a, 0]), 2 * a * ex, iz, n, n)    # inner +y wall, normal -y
    tris += grid_face(np.array([-a, -a, 0]), 2 * a * ey, iz, n, n)   # inner -x wall, normal +x
    tris += grid_face(np.array([a, -a, 0]), iz, 2 * a * ey, n, n)    # inner +x wall, normal -x
    tris += grid_face(np.array([-a, -a, 0]), 2 * a * ex, 2 * a * ey, n, n)  # floor, +z

    def outline(r):
        """4 n points counter-clockwise (seen from +z) around the square of half-width r."""
        pts = []
        corners = [(-r, -r), (r, -r), (r, r), (-r, r)]
        for k in range(4):
            (x0, y0), (x1, y1) = corners[k], corners[(k + 1) % 4]
            for i in range(n):
                t = i / n
                pts.append(np.array([x0 + t * (x1 - x0), y0 + t * (y1 - y0), z1]))
        return pts
    outer, inner_pts = outline(b), outline(a)
    for k in range(4 * n):
        o0, o1 = outer[k], outer[(k + 1) % (4 * n)]
        i0, i1 = inner_pts[k], inner_pts[(k + 1) % (4 * n)]
        tris += [(o0, o1, i1), (o0, i1, i0)]   # rim, +z
    return tris


def pressing_plate(size=218.0, thickness=10.0, n=8):
    """Plate with its bottom (pressing) face at z = 0, body above it."""
    return [tuple(p + np.array([0, 0, thickness]) for p in tri)
            for tri in plate(size, size, thickness, n)]


def box_solid(lo, hi, n=(1, 8, 8)):
    """Closed axis-aligned box from corner lo to hi (outward normals), faces as grids."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    d = hi - lo
    ex, ey, ez = np.array([d[0], 0, 0]), np.array([0, d[1], 0]), np.array([0, 0, d[2]])
    nx, ny, nz = n
    tris = []
    tris += grid_face(lo, ey, ex, ny, nx)            # -z
    tris += grid_face(lo + ez, ex, ey, nx, ny)       # +z
    tris += grid_face(lo, ex, ez, nx, nz)            # -y
    tris += grid_face(lo + ey, ez, ex, nz, nx)       # +y
    tris += grid_face(lo, ez, ey, nz, ny)            # -x
    tris += grid_face(lo + ex, ey, ez, ny, nz)       # +x
    return tris


if __name__ == "__main__":
    out = ROOT / "meshes"
    out.mkdir(exist_ok=True)
    write_binary_stl(out / "plate.stl", plate())
    write_binary_stl(out / "cylinder.stl", cylinder())
    write_binary_stl(out / "bulk-box.stl", open_box())
    write_binary_stl(out / "bulk-plate.stl", pressing_plate())
    write_binary_stl(out / "baler-plunger.stl", box_solid((-10, -44, -56.5), (0, 44, 56.5)))
    write_binary_stl(out / "baler-rail.stl", box_solid((1, -44, 0), (200, 44, 10), n=(8, 8, 1)))
    print("wrote the meshes in", out)
