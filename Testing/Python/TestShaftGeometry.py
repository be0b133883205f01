"""vtkShaftGeometryFilter on the Cornell box: the shaft is a closed convex polyhedron
that holds every segment between the reference boxes, the walk's "outside" items
really miss it, a clear pair gives an empty shaft, and bad input gives an error and
empty outputs."""
import random
import sys

import shaftradiosity
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand, vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkCellArray
from vtkmodules.vtkFiltersCore import vtkFeatureEdges, vtkTriangleFilter, vtkMassProperties
from vtkmodules.vtkFiltersCore import vtkDelaunay3D
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkFiltersModeling import vtkSelectEnclosedPoints

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def field(data, name):
    return vtk_to_numpy(data.GetFieldData().GetArray(name))


def cornell_box():
    source = shaftradiosity.vtkCornellBoxSource()
    source.Update()
    return source.GetOutput()


def cell_centre(pd, cell):
    b = pd.GetCell(cell).GetBounds()
    return ((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2)


def find_cells(pd, predicate):
    return [c for c in range(pd.GetNumberOfCells()) if predicate(cell_centre(pd, c), pd.GetCell(c))]


def shaft_planes(shaft):
    """Outward planes (n, d) of the shaft from its field data: the extent box's six
    faces and the plane set, widened by the tolerance as the shaft's tests are."""
    tol = float(field(shaft, "ShaftTolerance")[0])
    ext = field(shaft, "ExtentBox").reshape(6)
    planes = []
    for axis in range(3):
        n = [0.0, 0.0, 0.0]
        n[axis] = -1.0
        planes.append((tuple(n), ext[2 * axis] - tol))
        n = [0.0, 0.0, 0.0]
        n[axis] = 1.0
        planes.append((tuple(n), -ext[2 * axis + 1] - tol))
    count = int(field(shaft, "PlaneCount")[0])
    joining = count - int(field(shaft, "ReferencePlanes")[0])
    if count:
        for eq in field(shaft, "PlaneEquations").reshape(count, 4)[:joining]:
            planes.append(((eq[0], eq[1], eq[2]), eq[3] - tol))
    return planes


def reference_planes(shaft):
    """The patches' own planes (outward = behind the patch), last in PlaneEquations."""
    count = int(field(shaft, "PlaneCount")[0])
    joining = count - int(field(shaft, "ReferencePlanes")[0])
    if count == joining:
        return []
    return [((eq[0], eq[1], eq[2]), eq[3])
            for eq in field(shaft, "PlaneEquations").reshape(count, 4)[joining:]]


def face_planes(shaft):
    """Outward planes of the polyhedron itself, from its vertices (Newell normals): an
    independent description of the same volume."""
    import numpy as np

    pts = vtk_to_numpy(shaft.GetPoints().GetData())
    centre = pts.mean(axis=0)
    planes = []
    for c in range(shaft.GetNumberOfCells()):
        ids = [shaft.GetCell(c).GetPointId(i) for i in range(shaft.GetCell(c).GetNumberOfPoints())]
        loop = pts[ids]
        n = np.zeros(3)
        for i in range(len(loop)):
            n += np.cross(loop[i], loop[(i + 1) % len(loop)])
        n /= np.linalg.norm(n)
        d = -float(np.dot(n, loop.mean(axis=0)))
        check(np.dot(n, centre) + d < 0, "face %d is not outward" % c)
        check(np.all(np.abs(loop @ n + d) < 1e-6), "face %d is not planar" % c)
        planes.append((tuple(n), d))
    return planes


def separated(shaft, item_points, is_box):
    """Separating-axis test of two convex bodies: the shaft polyhedron (its vertices,
    face normals and edges) and an item (a box or a triangle). True when some axis
    (a face normal of either, or the cross product of an edge of each) has a gap."""
    import numpy as np

    pts = vtk_to_numpy(shaft.GetPoints().GetData()).astype(float)
    item = np.array(item_points, dtype=float)
    axes, shaft_edges = [], []
    for c in range(shaft.GetNumberOfCells()):
        cell = shaft.GetCell(c)
        loop = pts[[cell.GetPointId(i) for i in range(cell.GetNumberOfPoints())]]
        n = np.zeros(3)
        for i in range(len(loop)):
            n += np.cross(loop[i], loop[(i + 1) % len(loop)])
            shaft_edges.append(loop[(i + 1) % len(loop)] - loop[i])
        axes.append(n)
    if is_box:
        item_edges = list(np.eye(3))
        axes += item_edges
    else:
        item_edges = [item[1] - item[0], item[2] - item[1], item[0] - item[2]]
        axes.append(np.cross(item_edges[0], item_edges[1]))
    for e in shaft_edges:
        for f in item_edges:
            axes.append(np.cross(e, f))
    for a in axes:
        length = np.linalg.norm(a)
        if length < 1e-12:
            continue
        a = a / length
        p, q = pts @ a, item @ a
        if p.max() < q.min() - 1e-9 or q.max() < p.min() - 1e-9:
            return True
    return False


def outside_by(planes, p):
    return max(n[0] * p[0] + n[1] * p[1] + n[2] * p[2] + d for n, d in planes)


def random_in(box, rng, shrink=1.0):
    lo = [box[0], box[2], box[4]]
    hi = [box[1], box[3], box[5]]
    out = []
    for a in range(3):
        c, h = (lo[a] + hi[a]) / 2, (hi[a] - lo[a]) / 2 * shrink
        out.append(c + rng.uniform(-h, h))
    return out


def run_filter(pd, emitter=None, receiver=None, emitter_cells=None, receiver_cells=None,
               visited=True):
    f = shaftradiosity.vtkShaftGeometryFilter()
    f.SetInputData(pd)
    errors = []
    f.AddObserver(vtkCommand.ErrorEvent, lambda obj, event: errors.append(event))
    if emitter_cells is not None:
        f.UseCellListsOn()
        for c in emitter_cells:
            f.AddEmitterCellId(c)
        for c in receiver_cells:
            f.AddReceiverCellId(c)
    else:
        f.SetEmitterId(emitter)
        f.SetReceiverId(receiver)
    f.SetOutputVisitedItems(visited)
    f.Update()
    return f, f.GetOutput(0), f.GetOutput(1), errors


rng = random.Random(7)
pd = cornell_box()
light = find_cells(pd, lambda c, cell: abs(c[1] - 547.8) < 1e-6)
floor = find_cells(pd, lambda c, cell: abs(c[1]) < 1e-9 and cell.GetBounds()[3] < 1e-9)
check(len(light) == 9, "the Cornell box light has 9 cells (found %d)" % len(light))
# The floor patch under the short block, whose top spans about x 82..290, z 65..272.
under_short = min(floor, key=lambda c: (cell_centre(pd, c)[0] - 186) ** 2 + (cell_centre(pd, c)[2] - 168) ** 2)
short_block = find_cells(pd, lambda c, cell: cell.GetBounds()[3] <= 165.0 + 1e-9 and
                         cell.GetBounds()[2] < 165.0 and 82 - 1 <= c[0] <= 290 + 1 and
                         65 - 1 <= c[2] <= 272 + 1 and c[1] > 0)
short_block += find_cells(pd, lambda c, cell: abs(c[1] - 165.0) < 1e-9)
short_block = set(short_block)

# --- 1. The light against the floor patch under the short block --------------------------
for mode in ("single", "lists"):
    if mode == "single":
        f, shaft, walk, errors = run_filter(pd, emitter=light[4], receiver=under_short)
    else:
        f, shaft, walk, errors = run_filter(pd, emitter_cells=light, receiver_cells=[under_short])
    check(not errors, "%s: no error" % mode)
    check(shaft.GetNumberOfCells() >= 6, "%s: the shaft has faces" % mode)

    # Closed: no boundary or non-manifold edges.
    edges = vtkFeatureEdges()
    edges.SetInputData(shaft)
    edges.BoundaryEdgesOn()
    edges.NonManifoldEdgesOn()
    edges.FeatureEdgesOff()
    edges.ManifoldEdgesOff()
    edges.Update()
    check(edges.GetOutput().GetNumberOfCells() == 0,
          "%s: shaft is closed (%d boundary/non-manifold edges)" % (mode, edges.GetOutput().GetNumberOfCells()))
    part = vtk_to_numpy(shaft.GetCellData().GetArray("Part"))
    check(part.max() == 1 and part.min() == 0, "%s: faces from both the extent box and planes" % mode)

    planes = shaft_planes(shaft)
    reference_planes_ = reference_planes(shaft)
    tol = float(field(shaft, "ShaftTolerance")[0])
    faces = face_planes(shaft)
    tol = float(field(shaft, "ShaftTolerance")[0])
    box_a = field(shaft, "ReferenceBoxA").reshape(6)
    box_b = field(shaft, "ReferenceBoxB").reshape(6)

    # Every segment between the reference boxes is in the shaft, by the plane equations
    # and by the polyhedron's own faces.
    interior = vtkPoints()
    for i in range(400):
        pa, pb = random_in(box_a, rng), random_in(box_b, rng)
        t = rng.random()
        q = [pa[k] + t * (pb[k] - pa[k]) for k in range(3)]
        check(outside_by(planes, q) <= tol, "%s: segment point %s in shaft planes" % (mode, q))
        check(outside_by(faces, q) <= 1e-6, "%s: segment point %s in polyhedron" % (mode, q))
        # Well inside (away from the flat reference boxes): also by ray casting.
        pa, pb = random_in(box_a, rng, 0.5), random_in(box_b, rng, 0.5)
        t = rng.uniform(0.1, 0.9)
        interior.InsertNextPoint([pa[k] + t * (pb[k] - pa[k]) for k in range(3)])
    points = vtkPolyData()
    points.SetPoints(interior)
    tri = vtkTriangleFilter()
    tri.SetInputData(shaft)
    tri.Update()
    enclosed = vtkSelectEnclosedPoints()
    enclosed.SetInputData(points)
    enclosed.SetSurfaceData(tri.GetOutput())
    enclosed.Update()
    inside = vtk_to_numpy(enclosed.GetOutput().GetPointData().GetArray("SelectedPoints"))
    check(inside.all(), "%s: vtkSelectEnclosedPoints finds all %d interior segment points inside (%d)"
          % (mode, len(inside), inside.sum()))

    # The shaft is the convex hull of the two reference boxes: same volume.
    corners = vtkPoints()
    for box in (box_a, box_b):
        for i in range(8):
            corners.InsertNextPoint(box[i & 1], box[2 + ((i >> 1) & 1)], box[4 + ((i >> 2) & 1)])
    hull_in = vtkPolyData()
    hull_in.SetPoints(corners)
    hull = vtkDelaunay3D()
    hull.SetInputData(hull_in)
    hull_surface = vtkGeometryFilter()
    hull_surface.SetInputConnection(hull.GetOutputPort())
    hull_mass = vtkMassProperties()
    hull_mass.SetInputConnection(hull_surface.GetOutputPort())
    hull_mass.Update()
    shaft_mass = vtkMassProperties()
    shaft_mass.SetInputData(tri.GetOutput())
    shaft_mass.Update()
    check(abs(shaft_mass.GetVolume() - hull_mass.GetVolume()) < 1e-6 * hull_mass.GetVolume(),
          "%s: shaft volume %g equals the hull volume %g" % (mode, shaft_mass.GetVolume(), hull_mass.GetVolume()))

    # The candidate list: not empty, holds the short block, never a reference cell.
    count = int(field(shaft, "CandidateCount")[0])
    check(count > 0, "%s: candidates found" % mode)
    check(int(field(shaft, "ShaftEmpty")[0]) == 0, "%s: shaft not empty" % mode)
    check(int(field(walk, "CandidateCount")[0]) == count, "%s: both ports agree" % mode)
    cd = walk.GetCellData()
    cls = vtk_to_numpy(cd.GetArray("Classification"))
    cand = vtk_to_numpy(cd.GetArray("IsCandidate"))
    kind = vtk_to_numpy(cd.GetArray("ItemType"))
    cell_of = vtk_to_numpy(cd.GetArray("InputCellId"))
    item_id = vtk_to_numpy(cd.GetArray("ItemId"))
    candidate_cells = set(cell_of[(cand == 1) & (kind == 2)].tolist())
    check(candidate_cells & short_block, "%s: the short block is a candidate" % mode)
    references = set(light if mode == "lists" else [light[4]]) | {under_short}
    check(not (candidate_cells & references), "%s: no reference cell is a candidate" % mode)
    check(((kind == 0) & (cls == 3)).sum() == 12, "%s: two reference boxes" % mode)
    # Items on the list: one per candidate (boxes have 6 quads).
    listed = ((cand == 1) & (kind == 2)).sum() + ((cand == 1) & (kind == 1)).sum() // 6
    check(listed == count, "%s: %d candidate items drawn, %d counted" % (mode, listed, count))
    visited = int(field(shaft, "ItemsVisited")[0])
    drawn = (kind == 2).sum() + (kind == 1).sum() // 6
    check(drawn == visited, "%s: every visited item drawn (%d of %d)" % (mode, drawn, visited))

    # Every item the walk called outside really misses the shaft: some plane of the
    # shaft (field data) has the whole item beyond it, and the separating-axis test
    # against the polyhedron's own geometry proves them disjoint. Items called inside lie
    # wholly in the polyhedron.
    outside_items = inside_items = 0
    seen = set()
    for c in range(walk.GetNumberOfCells()):
        key = (int(kind[c]), int(item_id[c]))
        if kind[c] == 0 or key in seen:
            continue
        seen.add(key)
        cells = range(c, c + 6) if kind[c] == 1 else [c]
        pts = [walk.GetPoint(walk.GetCell(i).GetPointId(k))
               for i in cells for k in range(walk.GetCell(i).GetNumberOfPoints())]
        if cls[c] == 0:
            outside_items += 1
            by_plane = any(all(n[0] * p[0] + n[1] * p[1] + n[2] * p[2] + d > 0 for p in pts)
                           for n, d in planes)
            # A reference plane (a patch's own plane) also drops what lies on it or less
            # than half the tolerance in front: shadow segments start a full tolerance in
            # front of both patches, so such an item can never meet one.
            by_reference = any(all(n[0] * p[0] + n[1] * p[1] + n[2] * p[2] + d > -0.5 * tol for p in pts)
                               for n, d in reference_planes_)
            check(by_plane or by_reference, "%s: outside item %s beyond a shaft plane" % (mode, key))
            check(by_reference or separated(shaft, pts, kind[c] == 1),
                  "%s: outside item %s disjoint from the polyhedron" % (mode, key))
        elif cls[c] == 2:
            inside_items += 1
            check(all(outside_by(faces, p) <= 1e-6 for p in pts), "%s: inside item %s in the polyhedron" % (mode, key))
    check(outside_items > 0, "%s: the walk dropped some items" % mode)

    # Candidates only: the same list, fewer cells.
    g, shaft2, walk2, errors2 = (run_filter(pd, emitter=light[4], receiver=under_short, visited=False)
                                 if mode == "single" else
                                 run_filter(pd, emitter_cells=light, receiver_cells=[under_short], visited=False))
    cand2 = vtk_to_numpy(walk2.GetCellData().GetArray("IsCandidate"))
    kind2 = vtk_to_numpy(walk2.GetCellData().GetArray("ItemType"))
    check(((cand2 == 1) | (kind2 == 0)).all(), "%s: OutputVisitedItems off draws only candidates" % mode)
    check(((cand2 == 1) & (kind2 == 2)).sum() == ((cand == 1) & (kind == 2)).sum(),
          "%s: same candidates with OutputVisitedItems off" % mode)
    print("%s: %d planes, %d candidates, %d items visited, %d outside, %d inside"
          % (mode, int(field(shaft, "PlaneCount")[0]), count, visited, outside_items, inside_items))

# --- 2. A pair with nothing between ---------------------------------------------------------
# On the meshed Cornell box a floor patch far from the blocks and the ceiling patch above
# it see each other. The patches coplanar with them, touching the reference patches, are
# dropped by the patches' own planes: the shaft is empty and the solve casts no ray.
far_floor = min(floor, key=lambda c: (cell_centre(pd, c)[0] - 450) ** 2 + (cell_centre(pd, c)[2] - 105) ** 2)
ceiling = find_cells(pd, lambda c, cell: abs(c[1] - 548.8) < 1e-9)
far_ceiling = min(ceiling, key=lambda c: (cell_centre(pd, c)[0] - 450) ** 2 + (cell_centre(pd, c)[2] - 105) ** 2)
f, shaft, walk, errors = run_filter(pd, emitter=far_ceiling, receiver=far_floor)
cd = walk.GetCellData()
cells = vtk_to_numpy(cd.GetArray("InputCellId"))[
    (vtk_to_numpy(cd.GetArray("IsCandidate")) == 1) & (vtk_to_numpy(cd.GetArray("ItemType")) == 2)]
check(not errors, "far pair: no error")
check(len(cells) == 0, "far pair: no candidates (coplanar neighbours dropped), got %s" % list(cells))
check(int(field(shaft, "ShaftEmpty")[0]) == 1, "far pair: the shaft is empty")
check(int(field(shaft, "ReferencePlanes")[0]) == 2, "far pair: both patches' planes are in the set")

# Two floor patches: coplanar, so the solve builds no shaft; the filter draws the box
# shaft, a flat one, still closed (a slab as thick as the tolerance).
f, shaft, walk, errors = run_filter(pd, emitter=floor[0], receiver=floor[9])
edges = vtkFeatureEdges()
edges.SetInputData(shaft)
edges.FeatureEdgesOff()
edges.ManifoldEdgesOff()
edges.Update()
check(not errors and shaft.GetNumberOfCells() >= 6, "coplanar pair: a shaft")
check(int(field(shaft, "ReferencePlanes")[0]) == 0, "coplanar pair: the box shaft alone")
check(edges.GetOutput().GetNumberOfCells() == 0, "coplanar pair: the flat shaft is closed")

# Two facing patches alone, with a block off to the side: an empty shaft.
def quad_scene(quads):
    pts = vtkPoints()
    polys = vtkCellArray()
    for q in quads:
        ids = [pts.InsertNextPoint(p) for p in q]
        polys.InsertNextCell(len(ids), ids)
    out = vtkPolyData()
    out.SetPoints(pts)
    out.SetPolys(polys)
    return out


def box_quads(lo, hi):
    c = [(hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]) for i in range(8)]
    loops = [(0, 4, 6, 2), (1, 3, 7, 5), (0, 1, 5, 4), (2, 6, 7, 3), (0, 2, 3, 1), (4, 5, 7, 6)]
    return [[c[i] for i in loop] for loop in loops]


facing = quad_scene([[(0, 0, 0), (0, 0, 1), (1, 0, 1), (1, 0, 0)],        # floor, up
                     [(0, 3, 0), (1, 3, 0), (1, 3, 1), (0, 3, 1)]]        # ceiling, down
                    + box_quads((2, 0, 2), (3, 2, 3)))                   # a block aside
f, shaft, walk, errors = run_filter(facing, emitter=1, receiver=0)
check(not errors, "facing pair: no error")
check(int(field(shaft, "ShaftEmpty")[0]) == 1, "facing pair: ShaftEmpty = 1")
check(int(field(walk, "ShaftEmpty")[0]) == 1, "facing pair: ShaftEmpty = 1 on port 1")
check(int(field(shaft, "CandidateCount")[0]) == 0, "facing pair: no candidates")
check(shaft.GetNumberOfCells() == 6, "facing pair: the shaft is the extent box (%d faces)" % shaft.GetNumberOfCells())
# Move the block between them: no longer empty.
blocked = quad_scene([[(0, 0, 0), (0, 0, 1), (1, 0, 1), (1, 0, 0)],
                      [(0, 3, 0), (1, 3, 0), (1, 3, 1), (0, 3, 1)]]
                     + box_quads((0.4, 1, 0.4), (0.6, 2, 0.6)))
f, shaft, walk, errors = run_filter(blocked, emitter=1, receiver=0)
check(int(field(shaft, "ShaftEmpty")[0]) == 0, "blocked pair: ShaftEmpty = 0")
check(int(field(shaft, "CandidateCount")[0]) > 0, "blocked pair: candidates")

# --- 3. Bad input: an error event and empty outputs --------------------------------------
degenerate = quad_scene([[(0, 0, 0), (0, 0, 1), (1, 0, 1), (1, 0, 0)],
                         [(0, 3, 0), (1, 3, 0), (1, 3, 1), (0, 3, 1)],
                         [(5, 5, 5), (5, 5, 5), (5, 5, 5), (5, 5, 5)]])
n = pd.GetNumberOfCells()
bad = [
    ("emitter out of range", dict(pd=pd, emitter=n, receiver=0)),
    ("negative receiver", dict(pd=pd, emitter=light[0], receiver=-1)),
    ("emitter == receiver", dict(pd=pd, emitter=light[0], receiver=light[0])),
    ("degenerate cell", dict(pd=degenerate, emitter=2, receiver=0)),
    ("empty scene", dict(pd=vtkPolyData(), emitter=0, receiver=1)),
    ("empty cell list", dict(pd=pd, emitter_cells=light, receiver_cells=[])),
    ("lists overlap", dict(pd=pd, emitter_cells=light, receiver_cells=[light[2], under_short])),
]
for name, args in bad:
    scene = args.pop("pd")
    f, shaft, walk, errors = run_filter(scene, **args)
    check(len(errors) >= 1, "%s: error event" % name)
    check(shaft.GetNumberOfCells() == 0 and shaft.GetNumberOfPoints() == 0, "%s: empty shaft output" % name)
    check(walk.GetNumberOfCells() == 0 and walk.GetNumberOfPoints() == 0, "%s: empty walk output" % name)

# After an error the filter recovers with good ids.
f, shaft, walk, errors = run_filter(pd, emitter=light[4], receiver=under_short)
f.SetEmitterId(n + 5)
f.Update()
check(f.GetOutput(0).GetNumberOfCells() == 0, "bad id after good: empty")
f.SetEmitterId(light[4])
f.Update()
check(f.GetOutput(0).GetNumberOfCells() > 0, "good id after bad: shaft again")

# SetEmitterCellIds with a vtkIdList.
ids = vtkIdList()
for c in light:
    ids.InsertNextId(c)
g = shaftradiosity.vtkShaftGeometryFilter()
g.SetEmitterCellIds(ids)
check(g.GetEmitterCellIds().GetNumberOfIds() == 9, "SetEmitterCellIds copies the list")

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("ok")
