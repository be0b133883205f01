#!/usr/bin/python3
"""Writes the seed corpus of FuzzScene.cxx into corpus/ (see the layout there).
Each seed is a small scene the filters accept or reject for one known reason; the
fuzzer mutates from them. Run: /usr/bin/python3 Testing/Fuzz/make_corpus.py"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def v(x):
    """value(): bytes 0..199 are x / 20 (0 .. 9.95)."""
    s = int(round(x * 20))
    assert 0 <= s < 200
    return [s]


NAN, INF, NINF, HUGE = [200], [201], [202], [203]


def i(n):
    """integer(): byte s is s - 8."""
    assert -8 <= n <= 244
    return [n + 8]


def cell(n):
    """cellId(): byte s is s - 2."""
    return [n + 2]


def scene(points, polys, emission, reflectance, flags=0, extra_cells=(),
          radiosity=None, geometry=None, occupancy=None):
    b = [flags, len(points)]
    for p in points:
        for x in p:
            b += x if isinstance(x, list) else v(x)
    b.append(len(polys))
    for c in polys:
        b += c if isinstance(c, tuple) else [len(c)] + list(c)
    for cells in extra_cells:  # verts / lines / strips, as flagged
        b.append(len(cells))
        for c in cells:
            b += [len(c)] + list(c)
    for arr in (emission, reflectance):
        b += arr
    b += radiosity if radiosity is not None else (
        i(3) + i(2) + i(0) + i(0) + i(4) + i(1) + v(0.05) + v(0.05) + i(50) + v(0.5) + [0])
    b += geometry if geometry is not None else cell(0) + cell(1) + [0, 0]
    b += occupancy if occupancy is not None else v(0.25) + v(0.05) + i(50) + cell(-1) + cell(-1) + i(0)
    return bytes(b)


def grey(values, delta=0, kind=1, components=0):
    """Array: kind (1 double, 5 string, ...), component selector (0 -> 1, 1 -> 3, 4 -> 2),
    tuple delta (byte 4 = exact), values."""
    out = [kind, components, 4 + delta]
    for x in values:
        out += x if isinstance(x, list) else v(x)
    return out


NONE = [0]
QUADS = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (0, 1, 1), (1, 1, 1), (1, 0, 1)]
QUAD_CELLS = [[0, 1, 2, 3], [4, 5, 6, 7]]
BOX = [(x, y, z) for z in (0, 2) for y in (0, 2) for x in (0, 2)]
BOX_CELLS = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]

seeds = {
    "two_quads": scene(QUADS, QUAD_CELLS, grey([1, 0]), grey([0.5, 0.5])),
    "box": scene(BOX, BOX_CELLS, grey([1, 0, 0, 0, 0, 0]), grey([0.5] * 6),
                 geometry=cell(0) + cell(1) + [0, 0]),
    "box_rgb": scene(BOX, BOX_CELLS, grey([1, 1, 1] + [0] * 15, components=1),
                     grey([0.5] * 6), flags=16 | 128),
    "box_shaft_occupancy": scene(BOX, BOX_CELLS, grey([1, 0, 0, 0, 0, 0]), NONE,
                                 occupancy=v(0.25) + v(0.05) + i(50) + cell(0) + cell(1) + i(1)),
    "cell_lists": scene(BOX, BOX_CELLS, grey([1, 1, 0, 0, 0, 0]), grey([0.5] * 6), flags=32 | 64,
                        geometry=cell(0) + cell(1) + [2] + cell(0) + cell(2) + [1] + cell(1)),
    "nan_point": scene([(0, 0, 0), (1, 0, 0), (NAN, 1, 0), (0, 1, 0)] + QUADS[4:], QUAD_CELLS,
                       grey([1, 0]), grey([0.5, 0.5])),
    "inf_huge_points": scene([(INF, 0, 0), (1, 0, 0), (1, HUGE, 0), (0, 1, NINF)] + QUADS[4:],
                             QUAD_CELLS, grey([1, 0]), grey([0.5, 0.5])),
    "short_emission": scene(BOX, BOX_CELLS, grey([1, 0], delta=-4), grey([0.5] * 6)),
    "long_reflectance": scene(BOX, BOX_CELLS, grey([1] * 6), grey([0.5] * 10, delta=4)),
    "string_emission": scene(QUADS, QUAD_CELLS, grey([1, 0], kind=5), grey([0.5, 0.5])),
    "int_arrays": scene(QUADS, QUAD_CELLS, grey([1, 0], kind=3), grey([0, 0], kind=4)),
    "two_components": scene(QUADS, QUAD_CELLS, grey([1, 1, 0, 0], components=4), NONE),
    "small_polygons": scene(QUADS, [[], [0], [0, 1], [0, 1, 2], [4, 5, 6, 7]],
                            grey([1, 1, 1, 1, 1]), NONE),
    "big_polygon": scene([(x / 20.0, (x * 7 % 40) / 20.0, 0) for x in range(40)] + QUADS[4:],
                         [(245, 0, 1), [40, 41, 42, 43]], grey([1, 0]), NONE),
    "bad_point_ids": scene(QUADS, [[0, 1, 2, 250], [4, 5, 6, 253]], grey([1, 0]), NONE),
    "verts_lines_strips": scene(BOX, BOX_CELLS, grey([1] * 11), grey([0.5] * 11), flags=7,
                                extra_cells=([[0], [1, 2]], [[0, 1], [2, 3, 4]],
                                             [[0, 1, 2, 3]])),
    "absurd_properties": scene(BOX, BOX_CELLS, grey([1, 0, 0, 0, 0, 0]), NONE,
                               radiosity=[255, 254, 253, 255, 255, 254] + NAN + INF + [255] + NAN + [1],
                               geometry=[255, 0, 3] + [255, 0, 1] + [3] + [255, 255, 255],
                               occupancy=NAN + INF + [255] + [255, 0] + [255]),
    "empty": b"",
}

os.makedirs(os.path.join(HERE, "corpus"), exist_ok=True)
for name, data in seeds.items():
    with open(os.path.join(HERE, "corpus", name), "wb") as f:
        f.write(data)
print("%d seeds in %s" % (len(seeds), os.path.join(HERE, "corpus")))
