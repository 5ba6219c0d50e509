// meshsmooth._meshsmooth: the engine for Python, on NumPy arrays. The package's __init__.py holds
// the documented API (argument forms, meshio interop); this layer takes a mesh as points plus CSR
// cells (offsets, nodes), runs the engine with the GIL released, and hands arrays back without a
// copy: each result vector is moved into a capsule that owns it, and the NumPy array views it.
// Bad input raises ValueError with the engine's one-line message, the one the CLI prints.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/json_report.h"
#include "meshsmooth/meshsmooth.h"

namespace py = pybind11;

namespace meshsmooth::python {

/// Cell indices as the engine reads them: the caller's array itself when it is C-contiguous
/// uint32 or int64 (NumPy's default integer), else converted to uint32 once (the type caster
/// below, with the GIL held).
struct IndexArray {
  py::array array;
  bool wide = false;  ///< int64

  py::ssize_t ndim() const { return array.ndim(); }
  py::ssize_t size() const { return array.size(); }
  /// Entry k as a 64-bit value (the last offset, for the size check).
  int64_t at(py::ssize_t k) const {
    return wide ? static_cast<const int64_t*>(array.data())[k]
                : int64_t(static_cast<const uint32_t*>(array.data())[k]);
  }
};

}  // namespace meshsmooth::python

namespace pybind11::detail {
template <>
struct type_caster<meshsmooth::python::IndexArray> {
  PYBIND11_TYPE_CASTER(meshsmooth::python::IndexArray, const_name("numpy.ndarray"));
  bool load(handle source, bool convert) {
    if (isinstance<array>(source)) {
      const auto given = reinterpret_borrow<array>(source);
      const bool contiguous = (given.flags() & array::c_style) != 0;
      if (contiguous && given.dtype().is(dtype::of<uint32_t>())) {
        value = {given, false};
        return true;
      }
      if (contiguous && given.dtype().is(dtype::of<int64_t>())) {
        value = {given, true};
        return true;
      }
    }
    if (!convert) return false;
    auto converted = array_t<uint32_t, array::c_style | array::forcecast>::ensure(source);
    if (!converted) return false;
    value = {std::move(converted), false};
    return true;
  }
};
}  // namespace pybind11::detail

namespace meshsmooth::python {
namespace {

using PointArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A NumPy array over `values` (moved into a capsule that frees it with the array), `shape` its
/// shape in elements of T.
template <class V, class T>
py::array array_owning(V&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new std::decay_t<V>(std::forward<V>(values));
  py::capsule free_it(owned, [](void* p) { delete static_cast<std::decay_t<V>*>(p); });
  return py::array_t<T>(shape, reinterpret_cast<const T*>(owned->data()), free_it);
}

py::array points_array(std::vector<Vec3>&& points) {
  const auto n = py::ssize_t(points.size());
  return array_owning<std::vector<Vec3>, double>(std::move(points), {n, 3});
}

/// The mesh of (points, offsets, nodes), validated (mesh_from_arrays). Call without the GIL.
Mesh mesh_of(const PointArray& points, const IndexArray& offsets, const IndexArray& nodes,
             const std::string& source) {
  if (points.ndim() != 2 || (points.shape(1) != 2 && points.shape(1) != 3))
    throw MeshError(source + ": points must be an (N, 2) or (N, 3) array of floats");
  if (offsets.ndim() != 1 || offsets.size() < 1)
    throw MeshError(source + ": cell offsets must be a 1-D array starting at 0");
  const size_t num_elements = size_t(offsets.size()) - 1;
  if (nodes.ndim() != 1 || int64_t(nodes.size()) != offsets.at(py::ssize_t(num_elements)))
    throw MeshError(source + ": cell nodes must be a 1-D array of offsets[-1] node indices");
  if (offsets.wide != nodes.wide)
    throw MeshError(source + ": cell offsets and nodes must have the same integer type");
  const size_t num_points = size_t(points.shape(0));
  const int dim = int(points.shape(1));
  if (offsets.wide)
    return mesh_from_arrays(points.data(), num_points, dim,
                            static_cast<const int64_t*>(offsets.array.data()), num_elements,
                            static_cast<const int64_t*>(nodes.array.data()), source);
  return mesh_from_arrays(points.data(), num_points, dim,
                          static_cast<const uint32_t*>(offsets.array.data()), num_elements,
                          static_cast<const uint32_t*>(nodes.array.data()), source);
}

/// Options from {key: text form} (the option table's keys), refused as the CLI refuses them.
SmoothOptions options_of(const std::map<std::string, std::string>& given) {
  SmoothOptions o;
  o.keep_history = false;
  for (const auto& [key, value] : given) {
    if (!find_option(key)) throw MeshError("unknown option '" + key + "'");
    if (const std::string error = set_option(o, key, value); !error.empty()) throw MeshError(error);
  }
  return o;
}

Metric metric_of(const std::string& name) {
  SmoothOptions o;
  if (const std::string error = set_option(o, "metric", name); !error.empty())
    throw MeshError(error);
  return o.metric;
}

/// The points of a mesh where they lie in space, as a NumPy array (no copy when the mesh's plane
/// is the xy plane and `mesh` may give its points away).
py::array world_points_array(Mesh&& mesh) {
  if (!mesh.plane.rotated) return points_array(std::move(mesh.points));
  return points_array(world_points(mesh));
}

py::array quality(const PointArray& points, const IndexArray& offsets, const IndexArray& nodes,
                  const std::string& metric_name) {
  const Metric metric = metric_of(metric_name);
  std::vector<double> q;
  {
    py::gil_scoped_release unlocked;
    q = element_qualities(mesh_of(points, offsets, nodes, "cells"), metric);
  }
  const auto n = py::ssize_t(q.size());
  return array_owning<std::vector<double>, double>(std::move(q), {n});
}

std::string stats_json(const PointArray& points, const IndexArray& offsets, const IndexArray& nodes,
                       const std::string& metric_name, int bins, long long worst) {
  const Metric metric = metric_of(metric_name);
  if (bins < 1) throw MeshError("bins: " + std::to_string(bins) + " is outside [1, inf)");
  if (worst < 0) throw MeshError("worst: " + std::to_string(worst) + " is outside [0, inf)");
  py::gil_scoped_release unlocked;
  const Mesh mesh = mesh_of(points, offsets, nodes, "cells");
  const QualityStats stats = compute_quality_stats(mesh, metric, {bins, size_t(worst)});
  return cli::stats_to_json(stats, mesh, metric).dump();
}

// Pins are node ids of the caller's arrays: checked there, before a reordering renumbers them.
void check_pins(const SmoothOptions& o, const Mesh& mesh) {
  for (uint32_t id : o.boundary.pins)
    if (id >= mesh.num_nodes())
      throw MeshError("pins: node " + std::to_string(id) + " out of range (mesh has " +
                      std::to_string(mesh.num_nodes()) + " nodes)");
}

/// What smooth() returns: the smoothed points and the report (`meshsmooth smooth --report`'s
/// schema) as JSON text.
std::pair<py::array, std::string> smooth(const PointArray& points, const IndexArray& offsets,
                                         const IndexArray& nodes,
                                         const std::map<std::string, std::string>& given,
                                         const std::string& reorder_text) {
  const SmoothOptions o = options_of(given);
  const ReorderMode mode = reorder_mode(reorder_text, "reorder");
  std::vector<Vec3> result_points;
  std::string report_json;
  {
    py::gil_scoped_release unlocked;
    Mesh mesh = mesh_of(points, offsets, nodes, "cells");
    check_pins(o, mesh);
    const Metric metric = o.metric;
    cli::SmoothReport report;
    report.before = cli::stats_to_json(compute_quality_stats(mesh, metric), mesh, metric);
    report.before_both = cli::both_metrics_json(mesh);
    // As `meshsmooth smooth --reorder` (core/smoother/user_order.h): the same bits.
    UserOrderSmoother engine(std::move(mesh), o, mode);
    const RunReport run = engine.smoother().run();
    report.worst = engine.explain_worst(5);
    const Mesh& result = engine.user_mesh();
    report.effective = effective_options(o);
    report.after = cli::stats_to_json(compute_quality_stats(result, metric), result, metric);
    report.after_both = cli::both_metrics_json(result);
    report.run = &run;
    report.device_kind = cycle_device_name(o.device);
    if (o.device != CycleDevice::Cpu) report.device = &engine.smoother().device_status();
    report.reordered = engine.reordered();
    report.planar = result.dim == 2;
    report.plane_normal = plane_normal(result);
    report_json = cli::smooth_report_json(report).dump();
    // The engine's own positions go out as they are (no copy), unless the plane was rotated.
    Mesh out = engine.take_user_mesh();
    result_points = out.plane.rotated ? world_points(out) : std::move(out.points);
  }
  return {points_array(std::move(result_points)), std::move(report_json)};
}

py::dict cycle_dict(const CycleReport& c) {
  py::dict d;
  d["cycle"] = c.cycle;
  d["mean"] = c.mean_quality;
  d["min"] = c.min_quality;
  d["invalid"] = c.invalid;
  d["nodes_reset"] = c.nodes_reset;
  d["guard_rounds"] = c.guard_rounds;
  d["guarded"] = c.guarded;
  d["nodes_untangled"] = c.nodes_untangled;
  d["max_move"] = c.max_move;
  d["mean_move"] = c.mean_move;
  d["seconds"] = c.seconds;
  return d;
}

/// The Smoother for notebooks: one cycle per step(), or run() to the stopping rule.
class PySmoother {
 public:
  PySmoother(const PointArray& points, const IndexArray& offsets, const IndexArray& nodes,
             const std::map<std::string, std::string>& given) {
    SmoothOptions o = options_of(given);
    o.keep_history = true;  // undo in a notebook: jump_to()
    py::gil_scoped_release unlocked;
    Mesh mesh = mesh_of(points, offsets, nodes, "cells");
    check_pins(o, mesh);
    smoother_ = std::make_unique<Smoother>(std::move(mesh), o);
  }

  py::dict step() {
    CycleReport c;
    {
      py::gil_scoped_release unlocked;
      c = smoother_->step();
    }
    return cycle_dict(c);
  }

  std::string run() {
    cli::SmoothReport report;
    const Metric metric = smoother_->options().metric;
    RunReport run;
    {
      py::gil_scoped_release unlocked;
      report.before = cli::stats_to_json(compute_quality_stats(smoother_->mesh(), metric),
                                         smoother_->mesh(), metric);
      report.before_both = cli::both_metrics_json(smoother_->mesh());
      run = smoother_->run();
    }
    const Mesh& result = smoother_->mesh();
    report.effective = effective_options(smoother_->options());
    report.after = cli::stats_to_json(compute_quality_stats(result, metric), result, metric);
    report.after_both = cli::both_metrics_json(result);
    report.run = &run;
    report.device_kind = cycle_device_name(smoother_->options().device);
    report.planar = result.dim == 2;
    report.plane_normal = plane_normal(result);
    report.worst = smoother_->explain_worst(5);
    return cli::smooth_report_json(report).dump();
  }

  /// A copy: the Smoother swaps its position buffers between cycles, so a view would dangle.
  py::array positions() const {
    const Mesh& mesh = smoother_->mesh();
    return points_array(mesh.plane.rotated ? world_points(mesh) : std::vector<Vec3>(mesh.points));
  }

  py::array qualities() const {
    std::vector<double> q = smoother_->qualities();
    const auto n = py::ssize_t(q.size());
    return array_owning<std::vector<double>, double>(std::move(q), {n});
  }

  int cycles_done() const { return smoother_->cycles_done(); }
  size_t history_size() const { return smoother_->history().size(); }
  void jump_to(size_t index) {
    if (index >= smoother_->history().size())
      throw py::index_error("history index " + std::to_string(index) + " out of range (" +
                            std::to_string(smoother_->history().size()) + " snapshots)");
    smoother_->jump_to(index);
  }
  void reset() { smoother_->reset(); }

  void set_option(const std::string& key, const std::string& value) {
    if (!find_option(key)) throw MeshError("unknown option '" + key + "'");
    SmoothOptions o = smoother_->options();
    if (const std::string error = meshsmooth::set_option(o, key, value); !error.empty())
      throw MeshError(error);
    smoother_->set_options(std::move(o));
  }
  std::string option(const std::string& key) const {
    if (!find_option(key)) throw MeshError("unknown option '" + key + "'");
    return option_value(smoother_->options(), key);
  }

 private:
  std::unique_ptr<Smoother> smoother_;
};

/// read(): every array of the file's mesh, each handed over without a copy.
py::dict read(const std::string& path) {
  Mesh mesh;
  ReadReport rr;
  {
    py::gil_scoped_release unlocked;
    mesh = read_mesh(path, &rr);
  }
  const auto nn = py::ssize_t(mesh.num_nodes()), ne = py::ssize_t(mesh.num_elements());
  py::dict point_data, cell_data;
  if (!mesh.node_colors.empty())
    point_data["colors"] =
        array_owning<std::vector<uint8_t>, uint8_t>(std::move(mesh.node_colors), {nn, 4});
  if (!mesh.node_normals.empty())
    point_data["normals"] = points_array(std::move(mesh.node_normals));
  if (!mesh.node_uvs.empty())
    point_data["uvs"] = array_owning<std::vector<Vec2>, double>(std::move(mesh.node_uvs), {nn, 2});
  if (!mesh.node_tags.empty())
    point_data["tags"] =
        array_owning<std::vector<int64_t>, int64_t>(std::move(mesh.node_tags), {nn});
  if (!mesh.elem_colors.empty())
    cell_data["colors"] =
        array_owning<std::vector<uint8_t>, uint8_t>(std::move(mesh.elem_colors), {ne, 4});
  if (!mesh.elem_tags.empty())
    cell_data["tags"] =
        array_owning<std::vector<int64_t>, int64_t>(std::move(mesh.elem_tags), {ne});
  if (!mesh.elem_physical.empty())
    cell_data["physical"] =
        array_owning<std::vector<int64_t>, int64_t>(std::move(mesh.elem_physical), {ne});
  if (!mesh.elem_entity.empty())
    cell_data["entity"] =
        array_owning<std::vector<int64_t>, int64_t>(std::move(mesh.elem_entity), {ne});
  py::dict out;
  out["offsets"] =
      array_owning<std::vector<uint32_t>, uint32_t>(std::move(mesh.elem_offsets), {ne + 1});
  const auto corners = py::ssize_t(mesh.elem_nodes.size());
  out["nodes"] =
      array_owning<std::vector<uint32_t>, uint32_t>(std::move(mesh.elem_nodes), {corners});
  out["points"] = world_points_array(std::move(mesh));
  out["point_data"] = point_data;
  out["cell_data"] = cell_data;
  out["format"] = rr.format;
  out["messages"] = rr.messages;
  return out;
}

/// An attribute array from `data[key]` with `width` values per entry of `count`, or empty.
template <class T>
std::vector<T> attribute(const py::dict& data, const char* key, size_t count, size_t width) {
  if (!data.contains(key)) return {};
  auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(data[key]);
  if (!a || size_t(a.size()) != count * width)
    throw MeshError(std::string(key) + ": expected " + std::to_string(count) + " x " +
                    std::to_string(width) + " values");
  return std::vector<T>(a.data(), a.data() + a.size());
}

void write(const std::string& path, const PointArray& points, const IndexArray& offsets,
           const IndexArray& nodes, const py::dict& point_data, const py::dict& cell_data,
           const py::object& quality, bool binary, bool ascii, bool big_endian, int msh_version) {
  if (msh_version != 22 && msh_version != 41)
    throw MeshError("msh_version: " + std::to_string(msh_version) + " is not one of 22 | 41");
  Mesh mesh;
  {
    py::gil_scoped_release unlocked;
    mesh = mesh_of(points, offsets, nodes, "cells");
  }
  const size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
  auto colors = attribute<uint8_t>(point_data, "colors", nn, 4);
  mesh.node_colors = std::move(colors);
  auto normals = attribute<double>(point_data, "normals", nn, 3);
  for (size_t i = 0; i + 2 < normals.size(); i += 3)
    mesh.node_normals.push_back({normals[i], normals[i + 1], normals[i + 2]});
  auto uvs = attribute<double>(point_data, "uvs", nn, 2);
  for (size_t i = 0; i + 1 < uvs.size(); i += 2) mesh.node_uvs.push_back({uvs[i], uvs[i + 1]});
  mesh.node_tags = attribute<int64_t>(point_data, "tags", nn, 1);
  mesh.elem_colors = attribute<uint8_t>(cell_data, "colors", ne, 4);
  mesh.elem_tags = attribute<int64_t>(cell_data, "tags", ne, 1);
  mesh.elem_physical = attribute<int64_t>(cell_data, "physical", ne, 1);
  mesh.elem_entity = attribute<int64_t>(cell_data, "entity", ne, 1);
  WriteOptions wo;
  if (!quality.is_none()) {
    py::dict q;
    q["quality"] = quality;
    wo.element_quality = attribute<double>(q, "quality", ne, 1);
  }
  wo.binary = binary;
  wo.ascii = ascii;
  wo.big_endian = big_endian;
  wo.msh_version = msh_version;
  py::gil_scoped_release unlocked;
  write_mesh(mesh, path, wo);
}

}  // namespace
}  // namespace meshsmooth::python

PYBIND11_MODULE(_meshsmooth, m) {
  using namespace meshsmooth;
  using namespace meshsmooth::python;
  m.doc() = "meshsmooth's engine on NumPy arrays (the documented API is the meshsmooth package)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const MeshError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.attr("__version__") = meshsmooth::version();
  m.def("quality", &python::quality, py::arg("points"), py::arg("offsets"), py::arg("nodes"),
        py::arg("metric"));
  m.def("stats_json", &stats_json, py::arg("points"), py::arg("offsets"), py::arg("nodes"),
        py::arg("metric"), py::arg("bins"), py::arg("worst"));
  m.def("smooth", &python::smooth, py::arg("points"), py::arg("offsets"), py::arg("nodes"),
        py::arg("options"), py::arg("reorder"));
  m.def("read", &python::read, py::arg("path"));
  m.def("write", &python::write, py::arg("path"), py::arg("points"), py::arg("offsets"),
        py::arg("nodes"), py::arg("point_data"), py::arg("cell_data"), py::arg("quality"),
        py::arg("binary"), py::arg("ascii"), py::arg("big_endian"), py::arg("msh_version"));
  m.def("option_keys", [] {
    std::vector<std::string> keys;
    for (const OptionInfo& row : option_table()) keys.push_back(row.key);
    return keys;
  });
  py::class_<PySmoother>(m, "Smoother")
      .def(py::init<const PointArray&, const IndexArray&, const IndexArray&,
                    const std::map<std::string, std::string>&>(),
           py::arg("points"), py::arg("offsets"), py::arg("nodes"), py::arg("options"))
      .def("step", &PySmoother::step)
      .def("run", &PySmoother::run)
      .def_property_readonly("positions", &PySmoother::positions)
      .def_property_readonly("qualities", &PySmoother::qualities)
      .def_property_readonly("cycles_done", &PySmoother::cycles_done)
      .def_property_readonly("history_size", &PySmoother::history_size)
      .def("jump_to", &PySmoother::jump_to, py::arg("index"))
      .def("reset", &PySmoother::reset)
      .def("set_option", &PySmoother::set_option, py::arg("key"), py::arg("value"))
      .def("option", &PySmoother::option, py::arg("key"));
}
