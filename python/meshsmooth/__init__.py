"""meshsmooth: mesh-quality smoothing (SSO, Sun, Zhang & Gou 2015) on NumPy arrays.

A mesh is given as ``points`` and ``cells``:

- ``points``: an (N, 2) or (N, 3) array of floats (x y, or x y z; a planar mesh may lie in any
  plane, a mesh whose nodes are not on one plane is a surface).
- ``cells``: 0-based node indices, as an (M, k) integer array (all cells k-gons), a list of such
  blocks (in element order, e.g. triangles then quads), a list of polygons (one sequence each),
  or a :class:`Mesh`'s CSR pair ``(offsets, nodes)`` given as ``Cells(offsets, nodes)``.

Every function also takes a :class:`Mesh` (from :func:`read` or :func:`from_meshio`) in place of
``points`` with ``cells`` left out. Bad input raises ``ValueError`` with the one-line message the
``meshsmooth`` command line prints (file and line, or element); the smoothing runs with the GIL
released, so other Python threads go on meanwhile.

    >>> import meshsmooth
    >>> mesh = meshsmooth.read("assets/small/plate.obj")
    >>> points, report = meshsmooth.smooth(mesh, cycles=20)
    >>> report["after"]["quality"]["min"] > report["before"]["quality"]["min"]
    True
"""

import json as _json

import numpy as _np

from . import _meshsmooth

__version__ = _meshsmooth.__version__
__all__ = ["Cells", "Mesh", "Smoother", "quality", "stats", "smooth", "read", "write",
           "from_meshio", "to_meshio", "option_keys"]


def _indices(a):
    """Node indices the engine reads in place: a C-contiguous uint32 or int64 array (NumPy's
    default integer) as it is, anything else converted to uint32 once."""
    a = _np.asarray(a)
    if a.dtype in (_np.uint32, _np.int64) and a.flags.c_contiguous:
        return a
    return _np.ascontiguousarray(a, dtype=_np.uint32)


class Cells:
    """Cells in CSR form: cell ``e`` has the nodes ``nodes[offsets[e]:offsets[e + 1]]``."""

    def __init__(self, offsets, nodes):
        self.nodes = _indices(nodes)
        self.offsets = _np.ascontiguousarray(offsets, dtype=self.nodes.dtype)

    def __len__(self):
        return len(self.offsets) - 1

    def blocks(self):
        """The cells as a list of (M, k) arrays, one per run of equal-size cells, in order
        (views of ``nodes``, no copy)."""
        sizes = _np.diff(self.offsets)
        if len(sizes) == 0:
            return []
        starts = _np.flatnonzero(_np.diff(sizes)) + 1
        bounds = _np.concatenate(([0], starts, [len(sizes)]))
        return [self.nodes[self.offsets[a]:self.offsets[b]].reshape(b - a, sizes[a])
                for a, b in zip(bounds[:-1], bounds[1:])]


def _as_cells(cells):
    """Cells of any accepted form as CSR (no copy for a C-contiguous uint32 or int64 (M, k)
    array)."""
    if isinstance(cells, Cells):
        return cells
    if isinstance(cells, _np.ndarray) and cells.ndim == 2:
        m, k = cells.shape
        nodes = _indices(cells.reshape(-1))
        return Cells(_np.arange(0, (m + 1) * k, k, dtype=nodes.dtype), nodes)
    if isinstance(cells, (list, tuple)):
        sizes, parts = [], []
        for item in cells:
            a = _np.asarray(item)
            if a.ndim == 2:
                sizes.extend([a.shape[1]] * a.shape[0])
                parts.append(a.reshape(-1))
            elif a.ndim == 1:
                sizes.append(len(a))
                parts.append(a)
            else:
                raise ValueError("cells: each item must be a polygon (1-D) or a block (2-D)")
        offsets = _np.zeros(len(sizes) + 1, dtype=_np.uint32)
        _np.cumsum(sizes, out=offsets[1:])
        nodes = _np.concatenate(parts) if parts else _np.zeros(0, dtype=_np.uint32)
        return Cells(offsets, nodes)
    raise ValueError("cells: expected an (M, k) integer array, a list of blocks or polygons, "
                     "or meshsmooth.Cells(offsets, nodes)")


def _points_cells(points, cells):
    if isinstance(points, Mesh):
        if cells is not None:
            raise ValueError("cells: give either a Mesh or points and cells, not both")
        return points.points, points.cells
    if cells is None:
        raise ValueError("cells: missing (points and cells, or a Mesh)")
    p = _np.asarray(points, dtype=_np.float64)
    if p.ndim != 2 or p.shape[1] not in (2, 3):
        raise ValueError(f"points: expected an (N, 2) or (N, 3) array, got shape {p.shape}")
    return p, _as_cells(cells)


def _option_text(key, value):
    """An option's text form, as the command line takes it (core/smoother/option_table.h)."""
    if isinstance(value, bool) or isinstance(value, _np.bool_):
        return "on" if value else "off"
    if isinstance(value, (list, tuple, _np.ndarray)):
        return ",".join(_option_text(key, v) for v in value)
    if isinstance(value, (float, _np.floating)):
        return repr(float(value))
    if isinstance(value, (int, _np.integer)):
        return str(int(value))
    if isinstance(value, str):
        return value
    raise ValueError(f"{key}: cannot take a {type(value).__name__}")


def _options(given):
    """{option key: text} from keyword arguments (underscores for the keys' hyphens)."""
    out = {}
    for name, value in given.items():
        if value is None:
            continue
        key = name.replace("_", "-")
        out[key] = _option_text(key, value)
    return out


def option_keys():
    """The smoothing options' keys (the option table; ``meshsmooth smooth --help``)."""
    return list(_meshsmooth.option_keys())


class Mesh:
    """A mesh as NumPy arrays: ``points`` (N, 3), ``cells`` (:class:`Cells`), and the data the
    file carried, ``point_data`` (``colors`` (N, 4) uint8, ``normals`` (N, 3), ``uvs`` (N, 2),
    ``tags`` (N,) int64, and any others from meshio) and ``cell_data`` (``colors`` (M, 4) uint8,
    ``tags``, ``physical``, ``entity`` (M,) int64, ...), one row per node or cell."""

    def __init__(self, points, cells, point_data=None, cell_data=None):
        self.points = points
        self.cells = _as_cells(cells)
        self.point_data = dict(point_data or {})
        self.cell_data = dict(cell_data or {})

    def __repr__(self):
        return f"meshsmooth.Mesh({len(self.points)} points, {len(self.cells)} cells)"


def quality(points, cells=None, metric="auto"):
    """Quality of every cell, in cell order: an (M,) float array (signed, in [-1, 1], 1 for the
    regular cell, <= 0 for a degenerate or inverted one).

    ``metric``: ``auto`` (radius ratio for triangles, mean ratio otherwise), ``radius-ratio``,
    ``mean-ratio``, ``scaled-jacobian`` or ``min-angle``. Raises ValueError for an unknown metric
    or a mesh the engine refuses (see the module's docstring)."""
    p, c = _points_cells(points, cells)
    return _meshsmooth.quality(p, c.offsets, c.nodes, metric)


def stats(points, cells=None, metric="auto", bins=20, worst=10):
    """Quality statistics as a dict in the schema of ``meshsmooth stats --json``
    (docs/cli-stats.md): ``nodes``, ``elements``, ``metric``, ``quality`` (mean, min, max,
    invalid), ``by_size``, ``histogram`` (``bins`` bins over [0, 1]) and the ``worst`` cells."""
    p, c = _points_cells(points, cells)
    return _json.loads(_meshsmooth.stats_json(p, c.offsets, c.nodes, metric, bins, worst))


def smooth(points, cells=None, method="sso", cycles=50, pins=None, boundary="fixed",
           reorder="auto", **options):
    """Smooths the mesh; returns ``(new_points, report)``.

    ``new_points`` is an (N, 3) float array, in the input's node order (cells keep their
    numbering). ``report`` is a dict in the schema of ``meshsmooth smooth --report``
    (docs/engine.md): ``options`` (as they acted), ``before`` and ``after`` (the :func:`stats`
    schema), ``cycles`` (one entry per cycle), ``run``, ``finish``, ``polish``, ``worst``.

    ``method``: ``sso``, ``getme``, ``smart-laplace`` or ``laplace``; ``cycles``: most cycles;
    ``pins``: node ids (0-based) kept where they are; ``boundary``: ``fixed`` or ``slide``. Every
    other option of ``meshsmooth smooth`` is a keyword, its flag's name with ``_`` for ``-``
    (``stretch=2.0``, ``variant="paper"``, ``guard=False``, ``max_deviation=0.02``;
    :func:`option_keys`). ``reorder`` (``auto``, ``on``, ``off``) smooths large planar meshes in
    a space-filling-curve numbering, as the command line does: the same result, faster.

    The result equals ``meshsmooth smooth`` on the same mesh bit for bit. Raises ValueError with
    the command line's message for an option out of its bounds (``cycles: -1 is outside [0,
    100000]``), an unknown option, or a mesh the engine refuses."""
    p, c = _points_cells(points, cells)
    given = _options(dict(method=method, cycles=cycles, pins=pins, boundary=boundary, **options))
    new_points, report = _meshsmooth.smooth(p, c.offsets, c.nodes, given, reorder)
    return new_points, _json.loads(report)


class Smoother:
    """A smoothing run to step through, cycle by cycle (a notebook's loop)::

        s = meshsmooth.Smoother(mesh, stretch=1.5)
        for _ in range(10):
            cycle = s.step()              # one cycle: a dict, cycle["mean"], cycle["min"], ...
        plot(s.positions)                 # (N, 3) float array
        report = s.run()                  # on to the stopping rule: smooth()'s report

    Takes the mesh and the options as :func:`smooth` does. ``set_option(key, value)`` changes
    an option from the next cycle; ``reset()`` goes back to the input; ``jump_to(i)`` to the
    i-th snapshot (one per step, ``history_size`` of them)."""

    def __init__(self, points, cells=None, **options):
        p, c = _points_cells(points, cells)
        self._engine = _meshsmooth.Smoother(p, c.offsets, c.nodes, _options(options))
        self.report = None

    def step(self):
        """Runs one cycle; returns its report: ``cycle``, ``mean``, ``min``, ``invalid``,
        ``nodes_reset``, ``guarded``, ``max_move``, ``mean_move``, ``seconds``, ..."""
        return self._engine.step()

    def run(self):
        """Runs cycles to the stopping rule, then the finish passes; returns the report (also
        kept as ``report``), as :func:`smooth`'s."""
        self.report = _json.loads(self._engine.run())
        return self.report

    @property
    def positions(self):
        """The current node positions, an (N, 3) float array (a copy: the engine swaps its
        buffers between cycles)."""
        return self._engine.positions

    @property
    def qualities(self):
        """The current quality of every cell (the ``metric`` option)."""
        return self._engine.qualities

    @property
    def cycles_done(self):
        return self._engine.cycles_done

    @property
    def history_size(self):
        return self._engine.history_size

    def jump_to(self, index):
        """Back to snapshot ``index`` (0: the input), dropping the later ones."""
        self._engine.jump_to(index)

    def reset(self):
        """Back to the input positions."""
        self._engine.reset()

    def set_option(self, key, value):
        """Sets one option (``stretch``, ``guard``, ...) from the next cycle; ValueError when it
        is out of bounds, the options unchanged then."""
        k = key.replace("_", "-")
        self._engine.set_option(k, _option_text(k, value))

    def option(self, key):
        """An option's current value in its text form."""
        return self._engine.option(key.replace("_", "-"))


def read(path):
    """Reads a mesh file (.obj .off .ply .msh .vtk .stl, by extension) into a :class:`Mesh`, its
    arrays handed over from the reader without a copy. The mesh is validated as the command line
    validates it: planar elements come counter-clockwise. Raises ValueError
    ("FILE:LINE: what") for a malformed or missing file."""
    r = _meshsmooth.read(str(path))
    mesh = Mesh(r["points"], Cells(r["offsets"], r["nodes"]), r["point_data"], r["cell_data"])
    mesh.format = r["format"]
    mesh.messages = list(r["messages"])
    return mesh


def write(path, points, cells=None, point_data=None, cell_data=None, quality=None,
          binary=False, ascii=False, big_endian=False, msh_version="4.1"):
    """Writes a mesh, the format chosen by the extension, through a temporary file renamed into
    place (an existing file is never half-overwritten). ``points`` may be a :class:`Mesh`, whose
    data is written where the format holds it (``colors``, ``normals``, ``uvs``, ``tags`` per
    node; ``colors``, ``tags``, ``physical``, ``entity`` per cell); ``quality`` (one value per
    cell) goes where the format can carry it (VTK CELL_DATA, PLY, MSH). ``binary``: PLY or MSH
    binary; ``ascii``: STL ASCII; ``big_endian``: PLY binary big-endian; ``msh_version``: "4.1"
    or "2.2". Raises ValueError for an unknown extension, a format that cannot store the mesh, or
    a failed write."""
    if isinstance(points, Mesh):
        point_data = points.point_data if point_data is None else point_data
        cell_data = points.cell_data if cell_data is None else cell_data
    p, c = _points_cells(points, cells)
    versions = {"4.1": 41, "2.2": 22}
    if str(msh_version) not in versions:
        raise ValueError(f"msh_version: '{msh_version}' is not one of 2.2 | 4.1")
    _meshsmooth.write(str(path), p, c.offsets, c.nodes, dict(point_data or {}),
                      dict(cell_data or {}), None if quality is None else _np.asarray(quality),
                      binary, ascii, big_endian, versions[str(msh_version)])


_MESHIO_POLYGONS = {"triangle": 3, "quad": 4, "polygon": None}


def from_meshio(m):
    """A :class:`Mesh` from a ``meshio.Mesh``: its triangle, quad and polygon blocks, in order
    (other cells, e.g. lines and vertices, are left out), with ``point_data`` as it is and
    ``cell_data`` joined over the blocks kept (one row per cell)."""
    blocks, kept = [], []
    for i, block in enumerate(m.cells):
        kind = block.type
        if kind in _MESHIO_POLYGONS or kind.startswith("polygon"):
            blocks.append(_np.asarray(block.data))
            kept.append(i)
    if not blocks:
        raise ValueError("meshio mesh: no triangle, quad or polygon cells")
    cell_data = {name: _np.concatenate([_np.asarray(per_block[i]) for i in kept])
                 for name, per_block in m.cell_data.items()}
    return Mesh(_np.asarray(m.points, dtype=_np.float64), blocks, dict(m.point_data), cell_data)


def to_meshio(points, cells=None, point_data=None, cell_data=None):
    """A ``meshio.Mesh`` of the mesh: one block per run of equal-size cells (``triangle``,
    ``quad``, ``polygon``), point data as it is, cell data split over the blocks."""
    import meshio
    if isinstance(points, Mesh):
        point_data = points.point_data if point_data is None else point_data
        cell_data = points.cell_data if cell_data is None else cell_data
    p, c = _points_cells(points, cells)
    blocks = c.blocks()
    names = {3: "triangle", 4: "quad"}
    meshio_cells = [(names.get(b.shape[1], "polygon"), b) for b in blocks]
    bounds = _np.cumsum([0] + [len(b) for b in blocks])
    split = {name: [_np.asarray(v)[a:b] for a, b in zip(bounds[:-1], bounds[1:])]
             for name, v in (cell_data or {}).items()}
    return meshio.Mesh(p, meshio_cells, point_data=dict(point_data or {}), cell_data=split)
