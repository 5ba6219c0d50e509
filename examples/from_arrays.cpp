// A mesh from plain arrays: a 3 x 3 grid of unit quads whose four inner nodes were pushed off
// their places, smoothed with the inner nodes free and the boundary fixed. Usage: from_arrays OUT
#include <meshsmooth/meshsmooth.h>

#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) return std::fprintf(stderr, "usage: from_arrays OUT\n"), 2;
  std::vector<double> xy;  // node i * 4 + j at (j, i), the inner four moved
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const bool inner = i > 0 && i < 3 && j > 0 && j < 3;
      xy.insert(xy.end(), {j + (inner ? 0.3 * (i - 1.5) : 0.0), i + (inner ? 0.35 : 0.0)});
    }
  std::vector<uint32_t> offsets{0}, nodes;
  for (uint32_t i = 0; i < 3; ++i)
    for (uint32_t j = 0; j < 3; ++j) {
      nodes.insert(nodes.end(), {i * 4 + j, i * 4 + j + 1, i * 4 + j + 5, i * 4 + j + 4});
      offsets.push_back(uint32_t(nodes.size()));
    }
  try {
    meshsmooth::Mesh mesh = meshsmooth::mesh_from_arrays(
        xy.data(), xy.size() / 2, 2, offsets.data(), offsets.size() - 1, nodes.data());
    double mean_before = 0, min_before = 0;
    meshsmooth::mean_min_quality(mesh, meshsmooth::Metric::MeanRatio, &mean_before, &min_before);
    meshsmooth::Smoother smoother(std::move(mesh));
    const meshsmooth::RunReport report = smoother.run();
    std::printf("min %.4f -> %.4f in %zu cycles\n", min_before, report.min_after,
                report.cycles.size());
    meshsmooth::write_mesh(smoother.mesh(), argv[1]);
  } catch (const meshsmooth::MeshError& e) {
    return std::fprintf(stderr, "from_arrays: %s\n", e.what()), 2;
  }
}
