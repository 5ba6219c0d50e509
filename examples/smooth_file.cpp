// meshsmooth in ten lines: read a mesh, measure it, smooth it (one cycle, then to the stopping
// rule), read the report, save. Usage: smooth_file IN OUT (any format meshsmooth reads).
#include <meshsmooth/meshsmooth.h>

#include <cstdio>
#include <utility>

int main(int argc, char** argv) {
  if (argc != 3) return std::fprintf(stderr, "usage: smooth_file IN OUT\n"), 2;
  try {
    // Throws meshsmooth::MeshError "FILE:LINE: what" on bad input.
    meshsmooth::Mesh mesh = meshsmooth::read_mesh(argv[1]);
    const auto before = meshsmooth::compute_quality_stats(mesh, meshsmooth::Metric::Auto);
    meshsmooth::SmoothOptions options;  // SSO, fixed boundary; every field documented in options.h
    options.stop.cycles = 30;
    meshsmooth::Smoother smoother(std::move(mesh), options);
    const meshsmooth::CycleReport first = smoother.step();  // one cycle, as an editor steps
    const meshsmooth::RunReport report = smoother.run();    // to the stopping rule, then the passes
    std::printf("min %.4f -> %.4f (first cycle %.4f), mean %.4f -> %.4f, %d cycles\n",
                before.total.min, report.min_after, first.min_quality, before.total.mean,
                report.mean_after, smoother.cycles_done());
    meshsmooth::write_mesh(smoother.mesh(), argv[2]);
  } catch (const meshsmooth::MeshError& e) {
    return std::fprintf(stderr, "smooth_file: %s\n", e.what()), 2;
  }
}
