#!/usr/bin/python3
"""Writes a small office as a user's own mesh would come: an OBJ file with one group
per part, and the radiometry tables that light it.

    ./run python Examples/make_office.py [--output Examples/Data] [--cell-size 0.4]

The room is 4 m wide (x), 2.7 m high (y) and 3.5 m deep (z), open on its +z side like
the Cornell box, so that a camera there (ParaView's default one too) looks in. It has a
window in the left wall (daylight, the main light), a ceiling lamp, a desk and a
bookcase. Every face is a triangle, so that every format (STL has nothing else) keeps the
cell count and order. Written files:

- office.obj: groups in this order (GroupIds 0, 1, ...): see PARTS below;
- office_radiometry.csv: the table by group id (Assign Radiometry, key array GroupIds);
- office_cells.csv: the same by cell-id ranges, for formats that keep no group ids
  (STL, PLY): the faces are written group by group, so each group is one range.
"""
import argparse
import os

# name: (emission, reflectance), RGB. Emission in radiosity units (as the Cornell box's
# light, about 17 there); reflectance in [0, 1).
PARTS = [
    ("floor",    (0, 0, 0),          (0.45, 0.33, 0.22)),   # oak
    ("ceiling",  (0, 0, 0),          (0.80, 0.80, 0.80)),
    ("walls",    (0, 0, 0),          (0.70, 0.68, 0.62)),   # warm white paint
    ("window",   (6.0, 6.6, 7.5),    (0.10, 0.10, 0.10)),   # daylight through glass
    ("lamp",     (9.0, 8.0, 6.0),    (0.50, 0.50, 0.50)),   # warm ceiling panel
    ("desk",     (0, 0, 0),          (0.55, 0.38, 0.25)),
    ("bookcase", (0, 0, 0),          (0.30, 0.35, 0.55)),   # blue-painted
    ("books",    (0, 0, 0),          (0.65, 0.20, 0.15)),
]
W, H, D = 4.0, 2.7, 3.5


class Mesh:
    def __init__(self):
        self.points, self.groups = [], []  # groups: [(name, [faces])]

    def group(self, name):
        self.groups.append((name, []))

    def quad(self, a, b, c, d, n=1, m=1):
        """The quad a b c d (counter-clockwise seen from the side it faces, that is its
        normal by the right-hand rule) as n x m cells of two triangles each."""
        faces = self.groups[-1][1]
        lerp = lambda p, q, t: tuple(p[k] + (q[k] - p[k]) * t for k in range(3))
        grid = {}
        for i in range(n + 1):
            for j in range(m + 1):
                grid[i, j] = len(self.points)
                self.points.append(lerp(lerp(a, b, i / n), lerp(d, c, i / n), j / m))
        for i in range(n):
            for j in range(m):
                p00, p10, p11, p01 = grid[i, j], grid[i + 1, j], grid[i + 1, j + 1], grid[i, j + 1]
                faces.append((p00, p10, p11))
                faces.append((p00, p11, p01))

    def box(self, lo, hi):
        """A box with outward faces, one cell per face side (two triangles)."""
        (x0, y0, z0), (x1, y1, z1) = lo, hi
        self.quad((x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0))  # -x
        self.quad((x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1))  # +x
        self.quad((x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1))  # -y
        self.quad((x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0))  # +y
        self.quad((x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0))  # -z
        self.quad((x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1))  # +z


def office(cell):
    cells = lambda length: max(1, round(length / cell))
    m = Mesh()
    # Room surfaces face inward.
    m.group("floor")
    m.quad((0, 0, 0), (0, 0, D), (W, 0, D), (W, 0, 0), cells(W), cells(D))
    m.group("ceiling")
    m.quad((0, H, 0), (W, H, 0), (W, H, D), (0, H, D), cells(D), cells(W))
    m.group("walls")
    m.quad((0, 0, 0), (W, 0, 0), (W, H, 0), (0, H, 0), cells(H), cells(W))  # back, +z facing
    m.quad((0, 0, 0), (0, H, 0), (0, H, D), (0, 0, D), cells(D), cells(H))  # left, +x facing
    m.quad((W, 0, 0), (W, 0, D), (W, H, D), (W, H, 0), cells(H), cells(D))  # right, -x facing
    # The window: a pane just in front of the left wall, facing into the room.
    m.group("window")
    e = 0.01
    m.quad((e, 0.9, 0.8), (e, 2.2, 0.8), (e, 2.2, 2.6), (e, 0.9, 2.6), 2, 3)
    m.group("lamp")
    m.quad((2.4, H - e, 1.4), (3.0, H - e, 1.4), (3.0, H - e, 2.0), (2.4, H - e, 2.0))  # facing down
    m.group("desk")
    m.box((0.6, 0.72, 1.0), (1.4, 0.76, 2.4))      # top, against the window wall's light
    m.box((0.6, 0.0, 1.0), (1.4, 0.72, 1.04))      # two side panels
    m.box((0.6, 0.0, 2.36), (1.4, 0.72, 2.4))
    m.group("bookcase")
    x0, x1, z0, z1 = 2.6, 3.8, 0.02, 0.40
    m.box((x0, 0.0, z0), (x0 + 0.03, 2.0, z1))     # sides
    m.box((x1 - 0.03, 0.0, z0), (x1, 2.0, z1))
    for y in (0.0, 0.5, 1.0, 1.5, 1.97):
        m.box((x0 + 0.03, y, z0), (x1 - 0.03, y + 0.03, z1))
    m.group("books")
    for k, (x, h) in enumerate([(2.70, 0.30), (2.80, 0.26), (2.92, 0.32), (3.30, 0.28), (3.42, 0.3)]):
        shelf = 0.53 if k < 3 else 1.03
        m.box((x, shelf, 0.08), (x + 0.08, shelf + h, 0.34))
    return m


def write(mesh, folder):
    os.makedirs(folder, exist_ok=True)
    obj = os.path.join(folder, "office.obj")
    with open(obj, "w") as f:
        f.write("# A small office written by Examples/make_office.py (metres, y up).\n")
        for p in mesh.points:
            f.write("v %.6g %.6g %.6g\n" % p)
        for name, faces in mesh.groups:
            f.write("g %s\n" % name)
            for face in faces:
                f.write("f %s\n" % " ".join(str(i + 1) for i in face))
    radiometry = dict((name, (e, r)) for name, e, r in PARTS)
    header = ("# Radiometry of office.obj (Examples/make_office.py). Columns: key, name,\n"
              "# emission (1 or 3 numbers >= 0), reflectance (1 or 3 numbers in [0, 1)).\n")
    fmt = lambda v: " ".join("%g" % x for x in v)
    with open(os.path.join(folder, "office_radiometry.csv"), "w") as f:
        f.write(header + "# key: the GroupIds of vtkOBJReader, 0 for the first g group.\n")
        f.write("key, name, emission, reflectance\n")
        for k, (name, _) in enumerate(mesh.groups):
            e, r = radiometry[name]
            f.write("%d, %s, %s, %s\n" % (k, name, fmt(e), fmt(r)))
    with open(os.path.join(folder, "office_cells.csv"), "w") as f:
        f.write(header + "# key: cell-id ranges (first-last), one per group of office.obj.\n")
        f.write("key, name, emission, reflectance\n")
        first = 0
        for name, faces in mesh.groups:
            e, r = radiometry[name]
            f.write("%d-%d, %s, %s, %s\n" % (first, first + len(faces) - 1, name, fmt(e), fmt(r)))
            first += len(faces)
    return obj


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "Data"))
    parser.add_argument("--cell-size", type=float, default=0.5,
                        help="edge of the wall, floor and ceiling cells in metres")
    args = parser.parse_args()
    mesh = office(args.cell_size)
    obj = write(mesh, args.output)
    print("wrote %s (%d triangles in %d groups) and its tables"
          % (obj, sum(len(f) for _, f in mesh.groups), len(mesh.groups)))


if __name__ == "__main__":
    main()
