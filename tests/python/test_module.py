"""The Python module against the command line and its own promises: the same bits and the same
JSON as `meshsmooth` on the same mesh, arrays handed back without copies, the meshio round trip,
bad input raising ValueError with the CLI's message, a notebook's stepping loop, the GIL
released while smoothing."""
import json
import os
import pathlib
import subprocess
import threading
import time
import tracemalloc

import meshio
import numpy as np
import pytest

import meshsmooth

CLI = os.environ["MESHSMOOTH_CLI"]
SRC = pathlib.Path(os.environ["MESHSMOOTH_SOURCE_DIR"])
PLATE = SRC / "assets/small/plate.obj"
MIXED = SRC / "assets/small/mixed.obj"


def cli(*args):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)


def without_times(report):
    """A report without what a clock measured (seconds), which no two runs share."""
    if isinstance(report, dict):
        return {k: without_times(v) for k, v in report.items()
                if k not in ("seconds", "input", "output") and not k.endswith("_seconds")}
    if isinstance(report, list):
        return [without_times(v) for v in report]
    return report


@pytest.mark.parametrize("path,args", [
    (PLATE, []), (MIXED, []), (PLATE, ["--variant", "paper", "--cycles", "7"]),
    (MIXED, ["--method", "getme"]), (PLATE, ["--reorder", "on", "--stretch", "1.5"]),
])
def test_smooth_is_bit_identical_to_the_cli(tmp_path, path, args):
    out, report = tmp_path / "out.ply", tmp_path / "report.json"
    run = cli("smooth", path, "-o", out, "--binary", "--report", report, *args)
    assert run.returncode == 0, run.stderr
    kwargs = {}
    for flag, value in zip(args[::2], args[1::2]):
        kwargs[flag[2:].replace("-", "_")] = value
    reorder = kwargs.pop("reorder", "auto")
    points, py_report = meshsmooth.smooth(meshsmooth.read(path), reorder=reorder, **kwargs)
    expected = meshsmooth.read(out).points  # binary PLY: every double as the CLI had it
    assert points.shape == expected.shape
    assert np.array_equal(points, expected)
    assert without_times(py_report) == without_times(json.loads(report.read_text()))


def test_stats_are_the_clis_json():
    for path in (PLATE, MIXED):
        for metric in ("auto", "mean-ratio", "min-angle"):
            run = cli("stats", path, "--json", "--metric", metric)
            assert run.returncode == 0, run.stderr
            assert meshsmooth.stats(meshsmooth.read(path), metric=metric) == json.loads(run.stdout)


def test_quality_agrees_with_stats():
    mesh = meshsmooth.read(MIXED)
    q = meshsmooth.quality(mesh)
    s = meshsmooth.stats(mesh, worst=5)
    assert q.shape == (len(mesh.cells),)
    assert q.min() == s["quality"]["min"] and q.max() == s["quality"]["max"]
    assert list(np.argsort(q, kind="stable")[:5]) == s["worst"]


def owned_elsewhere(a):
    """The array views memory it does not own, kept alive by an engine capsule."""
    return not a.flags.owndata and type(a.base).__name__ == "PyCapsule"


def test_arrays_come_back_without_copies():
    mesh = meshsmooth.read(PLATE)
    assert owned_elsewhere(mesh.points)
    assert owned_elsewhere(mesh.cells.offsets) and owned_elsewhere(mesh.cells.nodes)
    points, _ = meshsmooth.smooth(mesh, cycles=3)
    assert owned_elsewhere(points)
    assert owned_elsewhere(meshsmooth.quality(points, mesh.cells))
    # Cells of the engine's own type go in as they are: the CSR nodes are the caller's array.
    tris = np.ascontiguousarray(mesh.cells.nodes.reshape(-1, 3))
    assert np.shares_memory(meshsmooth._as_cells(tris).nodes, tris)
    # Other forms are converted and give the same result.
    as_int64 = tris.astype(np.int64)
    as_list = [list(map(int, t)) for t in tris]
    q = meshsmooth.quality(points, tris)
    assert np.array_equal(meshsmooth.quality(points, as_int64), q)
    assert np.array_equal(meshsmooth.quality(points[:, :2].copy(), as_list), q)


def grid(n):
    """An n x n grid of unit squares, each cut into two triangles, as NumPy's default types."""
    xs, ys = np.meshgrid(np.arange(n + 1, dtype=np.float64), np.arange(n + 1, dtype=np.float64))
    points = np.stack([xs.ravel(), ys.ravel(), np.zeros(xs.size)], axis=1)
    points[:, :2] += 0.2 * np.sin(points[:, ::-1][:, :2] * 1.7)  # a distortion the cycles undo
    a = (np.arange(n)[None, :] + (n + 1) * np.arange(n)[:, None]).ravel()
    tris = np.concatenate([np.stack([a, a + 1, a + n + 2], 1), np.stack([a, a + n + 2, a + n + 1], 1)])
    return points, tris.astype(np.int64)


def test_smooth_reads_the_callers_arrays_in_place():
    # float64 points and int64 cells (NumPy's defaults) go in as they are: tracemalloc sees every
    # NumPy allocation and none of the engine's own, so a converted copy of either would show.
    # The CSR offsets of an (M, k) array are made (M + 1 entries) before the measurement.
    points, tris = grid(150)
    cells = meshsmooth._as_cells(tris)
    assert np.shares_memory(cells.nodes, tris) and cells.offsets.dtype == np.int64
    options = dict(cycles=2, finish=False, polish=False)
    tracemalloc.start()
    try:
        new_points, report = meshsmooth.smooth(points, cells, **options)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < min(points.nbytes, tris.nbytes) / 4, peak
    assert owned_elsewhere(new_points)
    assert report["after"]["quality"]["mean"] > report["before"]["quality"]["mean"]
    # The same bits as the engine's own index type, and points given as (N, 2).
    same, _ = meshsmooth.smooth(points[:, :2].copy(), tris.astype(np.uint32), **options)
    assert np.array_equal(same, new_points)


def test_int64_cells_out_of_range_raise_naming_the_element():
    points, tris = grid(3)
    tris[4, 1] = -1
    with pytest.raises(ValueError, match=r"element 4: node index -1 out of range \(mesh has 16 nodes\)"):
        meshsmooth.smooth(points, tris)
    tris[4, 1] = 2**40
    with pytest.raises(ValueError, match=r"element 4: node index 1099511627776 out of range"):
        meshsmooth.quality(points, tris)


def test_meshio_round_trip_keeps_point_and_cell_data(tmp_path):
    mesh = meshsmooth.read(MIXED)
    blocks = mesh.cells.blocks()
    assert sum(len(b) for b in blocks) == len(mesh.cells)
    temperature = np.linspace(0, 1, len(mesh.points))
    material = [np.full(len(b), i, dtype=np.int32) for i, b in enumerate(blocks)]
    names = {3: "triangle", 4: "quad"}
    m = meshio.Mesh(mesh.points, [(names.get(b.shape[1], "polygon"), b) for b in blocks],
                    point_data={"temperature": temperature}, cell_data={"material": material})
    ours = meshsmooth.from_meshio(m)
    assert np.array_equal(ours.cells.nodes, mesh.cells.nodes)
    points, report = meshsmooth.smooth(ours, cycles=5)
    assert report["after"]["quality"]["min"] > report["before"]["quality"]["min"]
    back = meshsmooth.to_meshio(points, ours.cells, ours.point_data, ours.cell_data)
    assert [c.type for c in back.cells] == [c.type for c in m.cells]
    for a, b in zip(back.cells, m.cells):
        assert np.array_equal(a.data, b.data)
    assert np.array_equal(back.point_data["temperature"], temperature)
    for a, b in zip(back.cell_data["material"], material):
        assert np.array_equal(a, b)
    # Through a file meshio writes and meshsmooth reads, the points come back as smoothed.
    meshio.write(tmp_path / "m.vtk", back, binary=False)
    assert np.allclose(meshsmooth.read(tmp_path / "m.vtk").points, points, rtol=0, atol=1e-12)


def test_write_then_read_keeps_the_mesh(tmp_path):
    mesh = meshsmooth.read(MIXED)
    q = meshsmooth.quality(mesh)
    for name, kw in (("m.ply", {"binary": True}), ("m.vtk", {}), ("m.off", {})):
        meshsmooth.write(tmp_path / name, mesh, quality=q, **kw)
        again = meshsmooth.read(tmp_path / name)
        assert np.array_equal(again.cells.offsets, mesh.cells.offsets)
        assert np.array_equal(again.cells.nodes, mesh.cells.nodes)
        assert np.allclose(again.points, mesh.points, rtol=0, atol=1e-12)


def cli_message(*args):
    run = cli(*args)
    assert run.returncode == 2
    assert run.stderr.startswith("meshsmooth: ")
    return run.stderr[len("meshsmooth: "):].strip()


def test_bad_files_raise_the_clis_message():
    bad = sorted((SRC / "tests/data/bad").iterdir())
    assert len(bad) > 10
    for path in bad:
        with pytest.raises(ValueError) as error:
            meshsmooth.read(path)
        assert str(error.value) == cli_message("stats", path), path


@pytest.mark.parametrize("option,value", [
    ("cycles", -1), ("stretch", float("nan")), ("stretch", float("inf")), ("tol", -1.0),
    ("method", "frob"), ("boundary", "free"), ("guard_partial_rounds", 10 ** 9),
])
def test_bad_options_raise_the_clis_message(tmp_path, option, value):
    with pytest.raises(ValueError) as error:
        meshsmooth.smooth(meshsmooth.read(PLATE), **{option: value})
    flag = "--" + option.replace("_", "-")
    text = {float("nan"): "nan", float("inf"): "inf"}.get(value, str(value))
    assert "--" + str(error.value) == cli_message("smooth", PLATE, "-o", tmp_path / "o.obj",
                                                  flag, text)


def test_bad_arrays_raise_value_error():
    points = np.array([[0, 0], [1, 0], [0, 1], [1, 1]], dtype=float)
    cases = [
        (points, np.array([[0, 1, 7]])),            # node out of range
        (points, np.array([[0, 1]])),               # two corners
        (points, np.array([[0, 1, 1]])),            # repeated node
        (np.array([[0, 0], [1, 0], [np.nan, 1]]), np.array([[0, 1, 2]])),
        (np.zeros((3, 4)), np.array([[0, 1, 2]])),  # 4 coordinates
    ]
    for p, c in cases:
        with pytest.raises(ValueError):
            meshsmooth.quality(p, c)
    with pytest.raises(ValueError, match="unknown option"):
        meshsmooth.smooth(points, np.array([[0, 1, 3, 2]]), frobnicate=1)
    with pytest.raises(ValueError, match="out of range"):
        meshsmooth.smooth(points, np.array([[0, 1, 3, 2]]), pins=[9])
    with pytest.raises(ValueError, match="metric"):
        meshsmooth.quality(points, np.array([[0, 1, 3, 2]]), metric="beauty")
    with pytest.raises(ValueError):
        meshsmooth.read(SRC / "no-such-file.obj")


def test_a_notebook_stepping_loop():
    mesh = meshsmooth.read(PLATE)
    s = meshsmooth.Smoother(mesh, stretch=1.5)
    start = s.positions
    means = []
    for k in range(1, 6):
        cycle = s.step()
        assert cycle["cycle"] == k and s.cycles_done == k
        q = meshsmooth.quality(s.positions, mesh.cells)
        assert cycle["mean"] == pytest.approx(q.mean(), abs=1e-12) and cycle["min"] == q.min()
        means.append(cycle["mean"])
    assert means[-1] > meshsmooth.quality(mesh).mean()
    assert s.history_size == 6
    s.set_option("stretch", 2.0)
    assert s.option("stretch") == "2"
    with pytest.raises(ValueError):
        s.set_option("stretch", -1.0)
    assert s.option("stretch") == "2"
    s.jump_to(0)
    assert np.array_equal(s.positions, start)
    report = s.run()
    assert report is s.report and report["after"]["quality"]["min"] > 0.5
    s.reset()
    assert np.array_equal(s.positions, start) and s.cycles_done == 0


def test_smoothing_releases_the_gil(tmp_path):
    grid = tmp_path / "grid.obj"
    assert cli("generate", "quad-grid", "--size", "20000", "--seed", "1", "-o", grid).returncode == 0
    mesh = meshsmooth.read(grid)
    done = threading.Event()
    started = threading.Event()
    seconds = []

    def work():
        started.set()
        t0 = time.perf_counter()
        meshsmooth.smooth(mesh, cycles=200, tol=0, finish=False, polish=False)
        seconds.append(time.perf_counter() - t0)
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    started.wait()
    ticks = 0
    while not done.is_set():
        time.sleep(0.001)  # needs the GIL back to go on: only when smooth() has let it go
        ticks += 1
    worker.join()
    # Held through the call, the GIL would let this loop tick once or twice; released, it ticks
    # about once a millisecond (the OS may sleep longer than asked: a quarter is enough).
    assert seconds[0] > 0.05 and ticks > seconds[0] * 1000 / 4
