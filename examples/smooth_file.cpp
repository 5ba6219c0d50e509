// meshsmooth in ten lines: read a mesh, measure it, smooth it (one cycle, then to the stopping
// rule), read the report, save. Usage: smooth_file IN OUT (any format meshsmooth reads).
#include <meshsmooth/meshsmooth.h>

#include <cstdio>
#include <utility>

int main(int argc, char** argv) {
  if (argc != 3) return std::fprintf(stderr, "usage: smooth_file IN OUT\n"), 2;
  try {
    ms::Mesh mesh = ms::read_mesh(argv[1]);  // throws ms::MeshError "FILE:LINE: what"
    const ms::QualityStats before = ms::compute_quality_stats(mesh, ms::Metric::Auto);
    ms::SmoothOptions options;  // SSO, fixed boundary; every field documented in options.h
    options.stop.cycles = 30;
    ms::Smoother smoother(std::move(mesh), options);
    const ms::CycleReport first = smoother.step();  // one cycle, as an editor steps
    const ms::RunReport report = smoother.run();    // on to the stopping rule, then the passes
    std::printf("min %.4f -> %.4f (first cycle %.4f), mean %.4f -> %.4f, %d cycles\n",
                before.total.min, report.min_after, first.min_quality, before.total.mean,
                report.mean_after, smoother.cycles_done());
    ms::write_mesh(smoother.mesh(), argv[2]);
  } catch (const ms::MeshError& e) {
    return std::fprintf(stderr, "smooth_file: %s\n", e.what()), 2;
  }
}
