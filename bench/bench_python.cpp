// meshsmooth_bench_python: the Python module's smooth() against the C++ call it wraps, on the
// Table 4 size mesh (bench_meshes.h), alternating in one process so that both see the same
// machine; the counter `ratio` is Python time / C++ time (issue 17: within 5 %).
//
// The C++ side is what a C++ caller holding the same arrays runs for the same result:
// mesh_from_arrays(), the Hilbert-curve order that `meshsmooth smooth` and meshsmooth.smooth()
// both use from 10^5 elements, Smoother::run(), the positions back in the caller's numbering. The
// Python side is meshsmooth.smooth(points, cells) on NumPy arrays made once, before the timing:
// its cost over the C++ call is the binding's (argument conversion, the report dict).
#include <benchmark/benchmark.h>
#include <pybind11/embed.h>
#include <pybind11/numpy.h>

#include <chrono>
#include <utility>
#include <vector>

#include "bench/bench_meshes.h"
#include "meshsmooth/meshsmooth.h"

namespace py = pybind11;

namespace meshsmooth::bench {
namespace {

using Clock = std::chrono::steady_clock;

struct Arrays {
  std::vector<double> xyz;  ///< 3 per node
  std::vector<uint32_t> offsets, nodes;
};

const Arrays& table4_arrays() {
  static const Arrays arrays = [] {
    const Mesh& mesh = table4_mesh();
    Arrays a;
    for (const Vec3& p : world_points(mesh)) a.xyz.insert(a.xyz.end(), {p.x, p.y, p.z});
    a.offsets = mesh.elem_offsets;
    a.nodes = mesh.elem_nodes;
    return a;
  }();
  return arrays;
}

double cxx_smooth(const Arrays& a) {
  const auto t0 = Clock::now();
  Mesh mesh = mesh_from_arrays(a.xyz.data(), a.xyz.size() / 3, 3, a.offsets.data(),
                               a.offsets.size() - 1, a.nodes.data());
  SmoothOptions options;
  options.keep_history = false;
  UserOrderSmoother engine(std::move(mesh), options, ReorderMode::Auto);
  benchmark::DoNotOptimize(engine.smoother().run());
  benchmark::DoNotOptimize(engine.take_user_mesh().points.data());
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void BM_PythonSmoothAgainstCxx(benchmark::State& state) {
  const Arrays& a = table4_arrays();
  const auto num_nodes = py::ssize_t(a.xyz.size() / 3);
  const auto num_triangles = py::ssize_t(a.offsets.size() - 1);
  py::module_::import("sys").attr("path").attr("insert")(0, MESHSMOOTH_PYTHON_DIR);
  const py::module_ meshsmooth = py::module_::import("meshsmooth");
  const py::array_t<double> points({num_nodes, py::ssize_t(3)}, a.xyz.data());
  const py::array_t<uint32_t> cells({num_triangles, py::ssize_t(3)}, a.nodes.data());
  double cxx = 0, python = 0;
  for (auto _ : state) {
    cxx += cxx_smooth(a);
    const auto t0 = Clock::now();
    const py::object result = meshsmooth.attr("smooth")(points, cells);
    python += std::chrono::duration<double>(Clock::now() - t0).count();
    benchmark::DoNotOptimize(result.ptr());
  }
  const double n = double(state.iterations());
  state.counters["elements"] = double(num_triangles);
  state.counters["cxx_seconds"] = cxx / n;
  state.counters["python_seconds"] = python / n;
  state.counters["ratio"] = python / cxx;
}

BENCHMARK(BM_PythonSmoothAgainstCxx)->Iterations(3)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
}  // namespace meshsmooth::bench

int main(int argc, char** argv) {
  const py::scoped_interpreter python;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
