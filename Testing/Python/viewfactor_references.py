"""Independent view-factor references for View3D's example geometries: the unit cube, two
parallel squares with a smaller square between them, and Pinney & Bean's test 4, an
L-shaped room. Nothing of the engine (or of View3D) is used: closed forms for pairs of
axis-aligned rectangles, view-factor algebra (sums over the pieces of a surface,
reciprocity), and, where part of a pair is hidden, Gauss-Legendre quadrature of exact
integrands split at every kink, which converges to near rounding.

Closed forms: the corner sums that integrate the differential factor over both of two
axis-aligned rectangles, parallel or perpendicular (as in Ehlert and Smith, "View factors
for perpendicular and parallel rectangular plates", J. Thermophysics 7, 1993), checked
by self_check against the published cube values 0.199824896 and 0.200043776 and against
plain Gauss-Legendre quadrature of the kernel over two offset pairs.

Pinney & Bean test 4 (BRE 1988): a room 3 high on the plan L = [0,3]x[0,1] u [0,1]x[0,3],
every surface an axis-aligned rectangle, the floor and ceiling each in three rectangles
that View3D combines (cmb). Its published table is not at hand, so the values here are
computed: every pair whose straight segments all stay inside the room by a closed form,
and the pairs the re-entrant vertical edge at (1, 1) partly hides by quadrature. Walls,
floor and ceiling are full height or horizontal and the edge is a full-height vertical
line, so whether two points see each other depends on their plan positions alone:

- two vertical walls: the height integrates in closed form, the double integral of
  1 / (d^2 + (z1 - z2)^2)^2 over two strips of height H being H atan(H / d) / d^3, and
  the plan integral over the two walls' positions runs over the visible part (for each
  position on one wall an interval of the other, ended where the line through the edge
  crosses it) by Gauss-Legendre split where that line passes a wall's end;
- a floor or ceiling rectangle (whose corner is the edge's foot) to anything: in polar
  coordinates about the edge's foot, every point of one ray sees the same part of the
  other surface (the line of sight past the edge is the same line), a rectangle or a
  convex polygon whose factor from a point is Lambert's exact contour sum; the angle is
  split where that line passes a corner of either surface.

`self_check()` compares two quadrature orders and the room's row sums with 1 (rounding).
"""
import math

import numpy as np

PI = math.pi


# --- Closed forms for axis-aligned rectangles -----------------------------------------------
def _parallel_corner(u, v, c):
    su, sv = math.hypot(v, c), math.hypot(u, c)
    return (u * su * math.atan(u / su) + v * sv * math.atan(v / sv)
            - 0.5 * c * c * math.log(u * u + v * v + c * c)) / (2 * PI)


def parallel_rectangles(a, b, c):
    """F from a = (x1, x2, y1, y2) to b = (xi1, xi2, eta1, eta2), the same axes, in facing
    parallel planes a distance c > 0 apart."""
    total = 0.0
    for i, x in enumerate(a[:2]):
        for j, y in enumerate(a[2:]):
            for k, xi in enumerate(b[:2]):
                for l, eta in enumerate(b[2:]):
                    total += (-1) ** (i + j + k + l) * _parallel_corner(x - xi, y - eta, c)
    return total / ((a[1] - a[0]) * (a[3] - a[2]))


def _perpendicular_corner(x, y, xi, eta):
    w, s = y - eta, x * x + xi * xi
    g = w * math.sqrt(s) * math.atan(w / math.sqrt(s)) if s > 0 else 0.0
    q = s + w * w
    if q > 0:  # (s - w^2) ln q -> 0 where both vanish
        g -= 0.25 * (s - w * w) * math.log(q)
    return g / (2 * PI)


def perpendicular_rectangles(a, b):
    """F from a = (x1, x2, y1, y2) to b = (xi1, xi2, eta1, eta2) in perpendicular planes:
    x, xi the distances from the planes' common line (>= 0, each rectangle on the front
    side of the other's plane), y, eta the positions along it."""
    total = 0.0
    for i, x in enumerate(a[:2]):
        for j, y in enumerate(a[2:]):
            for k, xi in enumerate(b[:2]):
                for l, eta in enumerate(b[2:]):
                    total += (-1) ** (i + j + k + l) * _perpendicular_corner(x, y, xi, eta)
    return total / ((a[1] - a[0]) * (a[3] - a[2]))


class Rect:
    """An axis-aligned rectangle: its plane `axis` = `at`, its front facing +axis
    (`facing` 1) or -axis (-1), and its extent lo..hi (3-vectors, lo[axis] = hi[axis])."""

    def __init__(self, axis, at, facing, lo, hi, name=""):
        self.axis, self.at, self.facing, self.name = axis, float(at), facing, name
        self.lo, self.hi = [float(v) for v in lo], [float(v) for v in hi]
        self.lo[axis] = self.hi[axis] = self.at

    def others(self):
        return [k for k in range(3) if k != self.axis]

    def area(self):
        a, b = self.others()
        return (self.hi[a] - self.lo[a]) * (self.hi[b] - self.lo[b])

    def normal(self):
        n = [0.0, 0.0, 0.0]
        n[self.axis] = float(self.facing)
        return np.array(n)

    def corners(self):
        """Counter-clockwise seen from the front."""
        a, b = self.others()
        p = []
        for u, v in ((self.lo[a], self.lo[b]), (self.hi[a], self.lo[b]),
                     (self.hi[a], self.hi[b]), (self.lo[a], self.hi[b])):
            q = [self.at] * 3
            q[a], q[b] = u, v
            p.append(q)
        p = np.array(p)
        turn = np.cross(p[1] - p[0], p[2] - p[1])
        return p if turn @ self.normal() > 0 else p[::-1]


def _front_extent(r, plane):
    """r's distances in front of `plane`'s plane along its axis (sorted); None where r is
    behind it (touching allowed). A rectangle across the plane is no case here."""
    d = sorted(((r.lo[plane.axis] - plane.at) * plane.facing,
                (r.hi[plane.axis] - plane.at) * plane.facing))
    if d[1] <= 0:
        return None
    if d[0] < 0:
        raise ValueError("%s lies across the plane of %s: split it" % (r.name, plane.name))
    return d


def unobstructed(p, q):
    """F(p -> q) with nothing between them: 0 where either lies behind the other."""
    if p.axis == q.axis:
        c = (q.at - p.at) * p.facing
        if c <= 0 or q.facing == p.facing:
            return 0.0
        a, b = p.others()
        return parallel_rectangles((p.lo[a], p.hi[a], p.lo[b], p.hi[b]),
                                   (q.lo[a], q.hi[a], q.lo[b], q.hi[b]), c)
    dq, dp = _front_extent(q, p), _front_extent(p, q)
    if dq is None or dp is None:
        return 0.0
    k = 3 - p.axis - q.axis
    return perpendicular_rectangles((dp[0], dp[1], p.lo[k], p.hi[k]),
                                    (dq[0], dq[1], q.lo[k], q.hi[k]))


# --- Exact point factors -------------------------------------------------------------------
def point_to_polygon(points, normal, polygon):
    """Lambert's contour sum: the factor from each point (rows of `points`, facing
    `normal`) to the polygon, which lies wholly in front of them."""
    a = polygon[None, :, :] - points[:, None, :]
    b = np.roll(a, -1, axis=1)
    c = np.cross(a, b)
    s = np.linalg.norm(c, axis=2)
    angle = np.arctan2(s, np.einsum("ijk,ijk->ij", a, b))
    with np.errstate(invalid="ignore", divide="ignore"):
        term = np.where(s > 0, (c @ normal) / np.where(s > 0, s, 1) * angle, 0.0)
    return np.abs(term.sum(axis=1)) / (2 * PI)


def _gauss(order):
    return np.polynomial.legendre.leggauss(order)


def _pieces(lo, hi, kinks):
    at = sorted({lo, hi} | {k for k in kinks if lo < k < hi})
    return list(zip(at[:-1], at[1:]))


# --- The L-shaped room ----------------------------------------------------------------------
CORNER = np.array([1.0, 1.0])  # the re-entrant vertical edge, in plan
HEIGHT = 3.0


def plan_visible(p, q):
    """The plan segment p -> q stays in L = [0,3]^2 less the open square (1,3)^2: it meets
    that square where the slab test finds a part of the segment inside it."""
    t0, t1 = 0.0, 1.0
    for k in range(2):
        d = q[k] - p[k]
        if abs(d) < 1e-300:
            if not (1 < p[k] < 3):
                return True
            continue
        a, b = (1 - p[k]) / d, (3 - p[k]) / d
        t0, t1 = max(t0, min(a, b)), min(t1, max(a, b))
    return not t1 > t0 + 1e-12


def _cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def visible_intervals(p, a, b):
    """The parts [t0, t1] of the plan segment a + t (b - a), t in [0, 1], seen from p: cut
    where the line through p and the edge crosses it, each part decided at its middle."""
    d = CORNER - p
    f0, f1 = _cross(d, a - p), _cross(d, b - p)
    cuts = [0.0, 1.0]
    if f0 != f1:
        t = f0 / (f0 - f1)
        if 0 < t < 1:
            cuts.insert(1, t)
    out = []
    for t0, t1 in zip(cuts[:-1], cuts[1:]):
        m = a + 0.5 * (t0 + t1) * (b - a)
        if plan_visible(p, m):
            if out and out[-1][1] == t0:
                out[-1] = (out[-1][0], t1)
            else:
                out.append((t0, t1))
    return out


def _plan_segment(w):
    """A vertical wall's plan segment (start, end) and its plan normal."""
    k = 1 - w.axis  # the plan axis along the wall (axis 0 or 1)
    a, b = np.array([0.0, 0.0]), np.array([0.0, 0.0])
    a[w.axis] = b[w.axis] = w.at
    a[k], b[k] = w.lo[k], w.hi[k]
    n = np.array([0.0, 0.0])
    n[w.axis] = w.facing
    return a, b, n


def wall_to_wall(p, q, order=24):
    """F(p -> q) between full-height walls, the edge hiding part: the height in closed
    form, the plan positions s (on p) and t (on q) by Gauss-Legendre over the visible
    part, split where the line through p(s) and the edge passes an end of q."""
    a, b, n1 = _plan_segment(p)
    c, d, n2 = _plan_segment(q)
    length = np.linalg.norm(b - a)
    u = (b - a) / length
    kinks = []
    for e in (c, d):
        # p(s) = a + s u, the edge and e on one line: cross(edge - p(s), e - edge) = 0.
        den = _cross(u, e - CORNER)
        if den != 0:
            kinks.append(_cross(CORNER - a, e - CORNER) / den)
    x, w = _gauss(order)
    total = 0.0
    for s0, s1 in _pieces(0.0, length, kinks):
        for xs, ws in zip(x, w):
            s = s0 + 0.5 * (s1 - s0) * (1 + xs)
            ps = a + s * u
            inner = 0.0
            for t0, t1 in visible_intervals(ps, c, d):
                t = t0 + 0.5 * (t1 - t0) * (1 + x)
                qs = c[None, :] + t[:, None] * (d - c)[None, :]
                delta = qs - ps[None, :]
                dist = np.linalg.norm(delta, axis=1)
                f = (delta @ n1) * (-(delta @ n2)) * np.arctan(HEIGHT / dist) / dist ** 3
                inner += 0.5 * (t1 - t0) * np.linalg.norm(d - c) * (w * f).sum()
            total += 0.5 * (s1 - s0) * ws * inner
    return total / (PI * length)


def _clip(polygon, keep):
    """Sutherland-Hodgman: the part of a convex plan polygon where keep(point) >= 0
    (keep affine)."""
    out = []
    for i in range(len(polygon)):
        a, b = polygon[i], polygon[(i + 1) % len(polygon)]
        fa, fb = keep(a), keep(b)
        if fa >= 0:
            out.append(a)
        if (fa >= 0) != (fb >= 0):
            out.append(a + fa / (fa - fb) * (b - a))
    return out


def _visible_parts(q, ray):
    """What of q is seen from the points of the ray from the edge's foot in direction
    `ray` (plan): 3-D polygons. All points of the ray see the same: their line of sight
    past the edge is the line of the ray."""
    probe = CORNER + 1e-3 * ray
    if q.axis == 2:
        a, b = q.others()
        plan = [np.array([q.lo[a], q.lo[b]]), np.array([q.hi[a], q.lo[b]]),
                np.array([q.hi[a], q.hi[b]]), np.array([q.lo[a], q.hi[b]])]
        parts = []
        for side in (1, -1):
            part = _clip(plan, lambda m, side=side: side * _cross(ray, m - CORNER))
            if len(part) >= 3:
                centre = sum(part) / len(part)
                if plan_visible(probe, centre):
                    parts.append(np.array([[m[0], m[1], q.at] for m in part]))
        return parts
    a, b, _ = _plan_segment(q)
    parts = []
    for t0, t1 in visible_intervals(probe, a, b):
        m0, m1 = a + t0 * (b - a), a + t1 * (b - a)
        parts.append(np.array([[m0[0], m0[1], 0.0], [m1[0], m1[1], 0.0],
                               [m1[0], m1[1], HEIGHT], [m0[0], m0[1], HEIGHT]]))
    return parts


def horizontal_to(p, q, order=24):
    """F(p -> q) from a floor or ceiling rectangle p with the edge's foot at one corner,
    in polar coordinates (r, phi) about it: each ray sees a fixed part of q, integrated
    exactly along the ray's points; phi split at the far corner of p and where the line
    of sight passes a corner of q."""
    a, b = p.others()
    plan = [(p.lo[a], p.lo[b]), (p.hi[a], p.lo[b]), (p.hi[a], p.hi[b]), (p.lo[a], p.hi[b])]
    assert (1.0, 1.0) in plan, "the edge's foot must be a corner of %s" % p.name
    lo, hi = np.array([p.lo[a], p.lo[b]]), np.array([p.hi[a], p.hi[b]])
    quadrant = np.sign(0.5 * (lo + hi) - CORNER)  # the quarter about the foot p spans
    start = math.atan2(quadrant[1], quadrant[0]) - 0.25 * PI
    end = start + 0.5 * PI

    def angle(v):  # v's direction within [start, start + 2 pi)
        return start + (math.atan2(v[1], v[0]) - start) % (2 * PI)

    if q.axis == 2:
        qa, qb = q.others()
        marks = [np.array([x, y]) for x in (q.lo[qa], q.hi[qa]) for y in (q.lo[qb], q.hi[qb])]
    else:
        marks = list(_plan_segment(q)[:2])
    kinks = [angle(np.array(corner) - CORNER) for corner in plan]
    for m in marks:
        if np.linalg.norm(m - CORNER) > 0:
            kinks += [angle(m - CORNER), angle(CORNER - m)]
    x, w = _gauss(order)
    normal = p.normal()
    total = 0.0
    for f0, f1 in _pieces(start, end, kinks):
        for xf, wf in zip(x, w):
            phi = f0 + 0.5 * (f1 - f0) * (1 + xf)
            ray = np.array([math.cos(phi), math.sin(phi)])
            reach = min((hi[k] - CORNER[k]) / ray[k] if ray[k] > 1e-15 else
                        (lo[k] - CORNER[k]) / ray[k] if ray[k] < -1e-15 else math.inf
                        for k in range(2))
            r = 0.5 * reach * (1 + x)
            points = np.column_stack([CORNER[0] + r * ray[0], CORNER[1] + r * ray[1],
                                      np.full_like(r, p.at)])
            seen = sum(point_to_polygon(points, normal, part) for part in _visible_parts(q, ray))
            total += 0.5 * (f1 - f0) * wf * 0.5 * reach * (w * r * seen).sum()
    return total / p.area()


def _wall(axis, at, facing, lo, hi, name):
    k = 1 - axis
    low, high = [0.0, 0.0, 0.0], [0.0, 0.0, HEIGHT]
    low[k], high[k] = lo, hi
    return Rect(axis, at, facing, low, high, name)


def _flat(at, facing, x0, x1, y0, y1, name=""):
    return Rect(2, at, facing, [x0, y0, at], [x1, y1, at], name)


# The room's pieces: (its surface in the file, 1..12, the arm it lies in, the rectangle). Walls 1 and 6 span the corner square ("hub") and an arm: split there, so
# that every pair of pieces lies in one convex part of the plan (both in the hub or one
# arm, or one in the hub) and is wholly seen, or lies in the two arms, E = [1,3]x[0,1]
# and N = [0,1]x[1,3], and may be partly hidden.
PINNEY_BEAN_PIECES = [
    (1, "hub", _wall(1, 0, +1, 0, 1, "wall y = 0, x < 1")),
    (1, "E", _wall(1, 0, +1, 1, 3, "wall y = 0, x > 1")),
    (2, "E", _wall(0, 3, -1, 0, 1, "wall x = 3")),
    (3, "E", _wall(1, 1, -1, 1, 3, "wall y = 1")),
    (4, "N", _wall(0, 1, -1, 1, 3, "wall x = 1")),
    (5, "N", _wall(1, 3, -1, 0, 1, "wall y = 3")),
    (6, "hub", _wall(0, 0, +1, 0, 1, "wall x = 0, y < 1")),
    (6, "N", _wall(0, 0, +1, 1, 3, "wall x = 0, y > 1")),
    (7, "hub", _flat(HEIGHT, -1, 0, 1, 0, 1, "ceiling, corner square")),
    (8, "hub", _flat(0, +1, 0, 1, 0, 1, "floor, corner square")),
    (9, "N", _flat(HEIGHT, -1, 0, 1, 1, 3, "ceiling, north arm")),
    (10, "E", _flat(HEIGHT, -1, 1, 3, 0, 1, "ceiling, east arm")),
    (11, "N", _flat(0, +1, 0, 1, 1, 3, "floor, north arm")),
    (12, "E", _flat(0, +1, 1, 3, 0, 1, "floor, east arm")),
]
# View3D's combination (cmb) of the file's surfaces: 9 and 10 into 7, 11 and 12 into 8.
PINNEY_BEAN_COMBINED = {k: k for k in range(1, 9)} | {9: 7, 10: 7, 11: 8, 12: 8}


def piece_factor(p, zone_p, q, zone_q, order=24):
    if {zone_p, zone_q} != {"E", "N"} or unobstructed(p, q) == 0:
        return unobstructed(p, q)  # wholly seen, or facing away
    if p.axis == 2:
        return horizontal_to(p, q, order)
    if q.axis == 2:
        return q.area() / p.area() * horizontal_to(q, p, order)  # reciprocity
    return wall_to_wall(p, q, order)


def combine(surface, area, factors, n):
    """Sums over the parts of a surface, as View3D combines surfaces: F(I -> J) = the sum
    over the parts i of I and j of J of A_i F(i -> j), over A_I (surface[i] = I, from 1)."""
    total = np.zeros(n)
    af = np.zeros((n, n))
    for i, si in enumerate(surface):
        total[si - 1] += area[i]
        for j, sj in enumerate(surface):
            af[si - 1, sj - 1] += area[i] * factors[i][j]
    return af / total[:, None], total


def pinney_bean(order=24, combined=True):
    """Pinney & Bean test 4's matrix and areas: over View3D's 8 combined surfaces (walls
    1-6, ceiling 7 with 9 and 10, floor 8 with 11 and 12), or over the file's 12."""
    pieces = PINNEY_BEAN_PIECES
    factors = [[piece_factor(p, zp, q, zq, order) for (_, zq, q) in pieces]
               for (_, zp, p) in pieces]
    files, area = [k for k, _, _ in pieces], [p.area() for _, _, p in pieces]
    F, A = combine(files, area, factors, 12)
    if not combined:
        return F, A
    return combine([PINNEY_BEAN_COMBINED[k] for k in range(1, 13)], A, F, 8)


def unit_cube():
    """The unit cube, its faces in the order of View3D's example: z = 0, x = 0, y = 0,
    z = 1, x = 1, y = 1, each facing in."""
    faces = [_flat(0, +1, 0, 1, 0, 1, "z = 0"), Rect(0, 0, +1, [0, 0, 0], [0, 1, 1], "x = 0"),
             Rect(1, 0, +1, [0, 0, 0], [1, 0, 1], "y = 0"), _flat(1, -1, 0, 1, 0, 1, "z = 1"),
             Rect(0, 1, -1, [1, 0, 0], [1, 1, 1], "x = 1"), Rect(1, 1, -1, [0, 1, 0], [1, 1, 1], "y = 1")]
    return np.array([[unobstructed(p, q) for q in faces] for p in faces]), np.ones(6)


# --- Two squares with a square between them -------------------------------------------------
def _corner_term(a, b, c):
    A, B = a / c, b / c
    sa, sb = math.sqrt(1 + A * A), math.sqrt(1 + B * B)
    return (A / sa * math.atan(B / sa) + B / sb * math.atan(A / sb)) / (2 * PI)


def _point_to_parallel_rect(px, py, r, c):
    """A point facing a parallel rectangle r = (x0, x1, y0, y1) a height c above it."""
    x0, x1, y0, y1 = r
    if x1 <= x0 or y1 <= y0:
        return 0.0
    return (_corner_term(x1 - px, y1 - py, c) - _corner_term(x0 - px, y1 - py, c)
            - _corner_term(x1 - px, y0 - py, c) + _corner_term(x0 - px, y0 - py, c))


def occluded_parallel_squares(blocker, h, order=24):
    """F from [0,1]^2 at z = 0 to [0,1]^2 at z = 1 with the rectangle `blocker` (x0, x1,
    y0, y1) at height h between: for each receiving point the emitter less the blocker's
    shadow on it (a rectangle), exactly; Gauss-Legendre over the receiver, split where a
    shadow edge crosses an emitter edge (the point factor is smooth between)."""
    s = 1 / h

    def kinks(lo, hi):
        return [(c - e * s) / (1 - s) for e in (lo, hi) for c in (0.0, 1.0)]

    x, w = _gauss(order)
    total = 0.0
    for ax, bx in _pieces(0.0, 1.0, kinks(blocker[0], blocker[1])):
        for ay, by in _pieces(0.0, 1.0, kinks(blocker[2], blocker[3])):
            for xi, wi in zip(x, w):
                for yj, wj in zip(x, w):
                    px, py = ax + 0.5 * (bx - ax) * (1 + xi), ay + 0.5 * (by - ay) * (1 + yj)
                    shadow = (px + (blocker[0] - px) * s, px + (blocker[1] - px) * s,
                              py + (blocker[2] - py) * s, py + (blocker[3] - py) * s)
                    hidden = (max(shadow[0], 0), min(shadow[1], 1), max(shadow[2], 0), min(shadow[3], 1))
                    total += 0.25 * (bx - ax) * (by - ay) * wi * wj * (
                        _point_to_parallel_rect(px, py, (0, 1, 0, 1), 1)
                        - _point_to_parallel_rect(px, py, hidden, 1))
    return total


def square_obstruction(order=24):
    """View3D's example square-obstruction.vs3: 1, the unit square at z = 0 facing up; 2,
    the one at z = 1 facing down; 3, [0, 0.5]^2 at z = 0.5 facing up, a radiating surface
    that also blocks. 3 faces away from 1; 1 sees 2 past 3."""
    f12 = occluded_parallel_squares((0.0, 0.5, 0.0, 0.5), 0.5, order)
    f23 = parallel_rectangles((0, 1, 0, 1), (0, 0.5, 0, 0.5), 0.5)
    return np.array([[0, f12, 0], [f12, 0, f23], [0, 4 * f23, 0]]), np.array([1, 1, 0.25])


def script_f(F, emissivity):
    """Hottel's total exchange factors of a gray, diffuse enclosure: the fraction of what
    surface i emits that surface j absorbs, after every reflection, times eps_i:
    eps_i [F (I - (1 - eps) F)^-1]_ij eps_j. Each row sums to eps_i in an enclosure."""
    e = np.asarray(emissivity, dtype=float)
    n = len(e)
    return e[:, None] * (F @ np.linalg.inv(np.eye(n) - (1 - e)[:, None] * F)) * e[None, :]


def _quadrature_check(order=40):
    """The corner sums against the kernel integrated by plain Gauss-Legendre over two
    pairs apart from each other (a smooth integrand): the worst relative difference."""
    x, w = _gauss(order)

    def nodes(lo, hi):
        return 0.5 * (lo + hi) + 0.5 * (hi - lo) * x, 0.5 * (hi - lo) * w

    worst = 0.0
    for a, b, c in (((0, 1, 0, 2), (2, 3, 1, 4), 1.5), ((0.5, 2, 0, 1), (-1, 0.7, 2, 3), 0.7)):
        (X, WX), (Y, WY), (XI, WXI), (ET, WET) = nodes(*a[:2]), nodes(*a[2:]), nodes(*b[:2]), nodes(*b[2:])
        u, v = X[:, None, None, None] - XI[None, None, :, None], Y[None, :, None, None] - ET[None, None, None, :]
        weights = WX[:, None, None, None] * WY[None, :, None, None] * WXI[None, None, :, None] * WET[None, None, None, :]
        direct = (weights * c * c / (PI * (u * u + v * v + c * c) ** 2)).sum() / ((a[1] - a[0]) * (a[3] - a[2]))
        worst = max(worst, abs(parallel_rectangles(a, b, c) / direct - 1))
    for a, b in (((1, 2, 0, 3), (0.5, 3, 1, 4)), ((0.3, 1, 0, 1), (1, 3, 2, 5))):
        (X, WX), (Y, WY), (XI, WXI), (ET, WET) = nodes(*a[:2]), nodes(*a[2:]), nodes(*b[:2]), nodes(*b[2:])
        px, py = X[:, None, None, None], Y[None, :, None, None]
        qx, qy = XI[None, None, :, None], ET[None, None, None, :]
        weights = WX[:, None, None, None] * WY[None, :, None, None] * WXI[None, None, :, None] * WET[None, None, None, :]
        direct = (weights * px * qx / (PI * (px * px + qx * qx + (py - qy) ** 2) ** 2)).sum() / (
            (a[1] - a[0]) * (a[3] - a[2]))
        worst = max(worst, abs(perpendicular_rectangles(a, b) / direct - 1))
    return worst


def self_check():
    """The checks that make these references trustworthy; returns the worst deviations."""
    worst = {"closed forms against quadrature (relative)": _quadrature_check()}
    worst["published cube"] = max(abs(unobstructed(_flat(0, 1, 0, 1, 0, 1), _flat(1, -1, 0, 1, 0, 1)) - 0.199824896),
                                  abs(unit_cube()[0][0, 1] - 0.200043776))
    fine, area = pinney_bean(48)
    coarse, _ = pinney_bean(24)
    worst["pinney-bean orders 24 and 48"] = abs(fine - coarse).max()
    worst["pinney-bean row sums"] = abs(fine.sum(axis=1) - 1).max()
    worst["pinney-bean reciprocity"] = abs(area[:, None] * fine - (area[:, None] * fine).T).max()
    worst["square obstruction orders 24 and 48"] = abs(square_obstruction(48)[0] - square_obstruction(24)[0]).max()
    return worst


if __name__ == "__main__":
    for k, v in self_check().items():
        print("%-40s %.3g" % (k, v))
    np.set_printoptions(precision=9, suppress=True, linewidth=160)
    print(pinney_bean()[0])
    print(square_obstruction()[0])
