// meshsmooth generate KIND -o OUT [--seed S] [--size N] [...]: the seeded generators of
// generate/generate.h, for tests, benchmarks, the bundled assets and the results tables.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "app/cli/commands.h"
#include "app/cli/progress.h"
#include "app/cli/volume_commands.h"
#include "core/mesh/error.h"
#include "core/quality/stats.h"
#include "generate/distort.h"
#include "generate/generate.h"
#include "generate/generate_surface.h"
#include "generate/generate_volume.h"

namespace meshsmooth::cli {
namespace {

struct GenerateArgs {
  std::string kind, out, surface;
  uint64_t seed = 1;
  size_t size = 0;  // 0: the kind's default
  std::optional<double> distortion, target_mean, target_min, grading, inverted_fraction;
  std::optional<int> max_size;
  bool quads = false;
};

const char* kKindsHelp =
    "quad-grid           perturbed structured quad grid on [0,1]^2 (optimum: the regular grid);\n"
    "                    --size cells (default 1024, square grid), --distortion (default 0.3)\n"
    "plate               mapped triangle plate with 3x2 circular holes;\n"
    "                    --size triangles (default 2304), --distortion (default 0.3)\n"
    "plate-unstructured  Delaunay gear plate with holes; --size triangles (default 20000),\n"
    "                    --grading (default 1), --distortion (default 0)\n"
    "curved-quad         32x32 quads of a curved annulus sector; --size quads (default 1024),\n"
    "                    --target-mean (default 0.4), --target-min (default 0.03)\n"
    "mixed               clipped Voronoi cells, sizes 3..8; --size cells (default 2000),\n"
    "                    --max-size (default 8), --target-mean (default 0: undistorted)\n"
    "tangled             mixed mesh with about half its elements inverted; --size cells\n"
    "                    (default 2000), --inverted-fraction (default 0.5)\n"
    "hard-plate          the results-table triangle plate (about 14,000 triangles)\n"
    "default             the editor's default mesh (poor mixed mesh of 3- to 6-gons)\n"
    "noisy-sphere        surface: jittered icosphere; --size triangles (default 5120),\n"
    "                    --distortion (jitter, default 0.45), --target-min (jitter floor, 0.05)\n"
    "holed-block         surface: block with a cylindrical hole, sharp edges; --size triangles\n"
    "                    (default 4096), --distortion (jitter, default 0.45), --target-min,\n"
    "                    --quads (quads, not triangles)\n"
    "jittered-surface    --surface FILE with its nodes jittered along it (sharp edges kept);\n"
    "                    --distortion (jitter, default 0.45), --target-min (jitter floor)\n"
    "tet-box             volume: unit cube of jittered tetrahedra (6 per grid cube); --size\n"
    "                    cells (default 3072), --distortion (default 0.3 of a cube side)\n"
    "hex-grid            volume: jittered hexahedral grid; --size cells (default 512),\n"
    "                    --distortion (default 0.3)\n"
    "prism-tet           volume: prisms below, tetrahedra above, conforming; --size cells\n"
    "                    (default 2048), --distortion (default 0.3)";

// Rejects options that the kind does not take, naming the option and the ones it does take.
void allow_only(const GenerateArgs& a, std::initializer_list<std::string> allowed) {
  const std::pair<std::string, bool> given[] = {{"--size", a.size > 0},
                                                {"--distortion", bool(a.distortion)},
                                                {"--target-mean", bool(a.target_mean)},
                                                {"--target-min", bool(a.target_min)},
                                                {"--grading", bool(a.grading)},
                                                {"--max-size", bool(a.max_size)},
                                                {"--inverted-fraction", bool(a.inverted_fraction)},
                                                {"--surface", !a.surface.empty()},
                                                {"--quads", a.quads}};
  std::string takes = "--seed";
  for (const std::string& name : allowed) takes += " " + name;
  for (const auto& [name, is_given] : given)
    if (is_given && std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      throw MeshError("generate " + a.kind + ": " + name + " does not apply (it takes " + takes +
                      ")");
}

int side_for(size_t elements) {
  return std::max(1, int(std::lround(std::sqrt(double(elements)))));
}

GeneratedMesh run_generator(const GenerateArgs& a) {
  const bool sized = a.size > 0;
  if (a.kind == "quad-grid") {
    allow_only(a, {"--size", "--distortion"});
    QuadGridOptions o;
    o.seed = a.seed;
    if (sized) o.nx = o.ny = side_for(a.size);
    if (a.distortion) o.distortion = *a.distortion;
    return generate_quad_grid(o);
  }
  if (a.kind == "plate") {
    allow_only(a, {"--size", "--distortion"});
    StructuredPlateOptions o;
    o.seed = a.seed;
    // 3 x 2 tiles of 4 blocks, cells x layers quads each, two triangles per quad; layers = 3/4
    // cells keeps the cells about square: 36 cells^2 triangles.
    if (sized) {
      o.cells = std::max(1, int(std::lround(std::sqrt(double(a.size) / 36.0))));
      o.layers = std::max(1, int(std::lround(0.75 * o.cells)));
    }
    if (a.distortion) o.distortion = *a.distortion;
    return generate_plate_structured(o);
  }
  if (a.kind == "plate-unstructured") {
    allow_only(a, {"--size", "--grading", "--distortion"});
    GearPlateOptions o;
    o.seed = a.seed;
    if (sized) o.target_elements = a.size;
    if (a.grading) o.grading = *a.grading;
    if (a.distortion) o.distortion = *a.distortion;
    return generate_plate_unstructured(o);
  }
  if (a.kind == "curved-quad") {
    allow_only(a, {"--size", "--target-mean", "--target-min"});
    CurvedQuadOptions o;
    o.seed = a.seed;
    if (sized) o.n_radial = o.n_angular = std::max(2, side_for(a.size));
    if (a.target_mean) o.target_mean = *a.target_mean;
    if (a.target_min) o.target_min = *a.target_min;
    return generate_curved_quad(o);
  }
  if (a.kind == "mixed") {
    allow_only(a, {"--size", "--max-size", "--target-mean"});
    MixedOptions o;
    o.seed = a.seed;
    if (sized) o.target_elements = a.size;
    if (a.max_size) o.max_size = *a.max_size;
    if (a.target_mean) o.target_mean = *a.target_mean;
    return generate_mixed(o);
  }
  if (a.kind == "tangled") {
    allow_only(a, {"--size", "--inverted-fraction"});
    TangledOptions o;
    o.seed = a.seed;
    if (sized) o.target_elements = a.size;
    if (a.inverted_fraction) o.inverted_fraction = *a.inverted_fraction;
    return generate_tangled(o);
  }
  if (a.kind == "hard-plate" || a.kind == "default") {
    allow_only(a, {});
    return a.kind == "hard-plate" ? generate_hard_plate(a.seed) : generate_default_mesh(a.seed);
  }
  if (a.kind == "noisy-sphere") {
    allow_only(a, {"--size", "--distortion", "--target-min"});
    NoisySphereOptions o;
    o.seed = a.seed;
    // 20 * 4^s triangles.
    if (sized)
      o.subdivisions = std::clamp(int(std::lround(std::log(a.size / 20.0) / std::log(4.0))), 0, 8);
    if (a.distortion) o.jitter = *a.distortion;
    if (a.target_min) o.quality_floor = *a.target_min;
    return generate_noisy_sphere(o);
  }
  if (a.kind == "holed-block") {
    allow_only(a, {"--size", "--distortion", "--target-min", "--quads"});
    HoledBlockOptions o;
    o.quads = a.quads;
    o.seed = a.seed;
    // around = 8 L, radial = vertical = L: 64 L^2 triangles.
    if (sized) {
      const int layers = std::max(1, int(std::lround(std::sqrt(double(a.size) / 64.0))));
      o.around = 8 * layers;
      o.radial = o.vertical = layers;
    }
    if (a.distortion) o.jitter = *a.distortion;
    if (a.target_min) o.quality_floor = *a.target_min;
    return generate_holed_block(o);
  }
  if (a.kind == "jittered-surface") {
    allow_only(a, {"--surface", "--distortion", "--target-min"});
    if (a.surface.empty()) throw MeshError("generate jittered-surface: needs --surface FILE");
    SurfaceJitterOptions o;
    o.seed = a.seed;
    if (a.distortion) o.jitter = *a.distortion;
    if (a.target_min) o.quality_floor = *a.target_min;
    return generate_jittered_surface(read_mesh(a.surface), o);
  }
  throw MeshError("generate: unknown kind '" + a.kind +
                  "' (quad-grid, plate, plate-unstructured, curved-quad, mixed, tangled, "
                  "hard-plate, default, noisy-sphere, holed-block, jittered-surface, tet-box, "
                  "hex-grid, prism-tet)");
}

// A finite number in [lo, hi]: CLI::Range lets NaN through, as every comparison with it is false.
CLI::Validator finite_in(double lo, double hi) {
  char text[64];
  std::snprintf(text, sizeof text, "[%g, %g]", lo, hi);
  const std::string bounds = text;
  return CLI::Validator(
      [lo, hi, bounds](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !(v >= lo && v <= hi))
          return "'" + text + "' is not a number in " + bounds;
        return {};
      },
      bounds);
}

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "generate", "Write a seeded test mesh (same seed, same mesh on every platform)");
  cmd->footer(std::string("KIND is one of:\n") + kKindsHelp);
  auto a = std::make_shared<GenerateArgs>();
  cmd->add_option("KIND", a->kind, "what to generate (see the list below)")->required();
  cmd->add_option("-o,--output", a->out, "output mesh (format by extension)")->required();
  cmd->add_option("--seed", a->seed, "random seed (default 1)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            return text.find('-') == std::string::npos ? "" : "a seed is not negative";
          },
          ""));
  cmd->add_option("--size", a->size, "about this many elements (kind-specific default)")
      ->check(CLI::Range(size_t(1), size_t(50'000'000)));
  cmd->add_option("--distortion", a->distortion,
                  "interior jitter, fraction of the local edge length (quad-grid, plates)")
      ->check(finite_in(0, 1));
  cmd->add_option("--target-mean", a->target_mean,
                  "distort to this mean quality (curved-quad, mixed)")
      ->check(finite_in(0, 1));
  cmd->add_option("--target-min", a->target_min,
                  "planted worst quality (curved-quad); the jitter's radius-ratio floor (surfaces, "
                  "default 0.05)")
      ->check(finite_in(0, 1));
  cmd->add_option("--grading", a->grading,
                  "size ratio coarsest/finest towards holes and tooth roots (plate-unstructured)")
      ->check(finite_in(1, 1000));
  cmd->add_flag("--quads", a->quads, "keep the quads (holed-block: a quad CAD surface)");
  cmd->add_option("--max-size", a->max_size, "largest polygon (mixed, 4..16)");
  cmd->add_option("--surface", a->surface, "input surface mesh (jittered-surface)");
  cmd->add_option("--inverted-fraction", a->inverted_fraction,
                  "fraction of elements to invert (tangled)")
      ->check(finite_in(0, 1));
  cmd->callback([a] {
    if (parse_volume_grid_kind(a->kind)) {
      allow_only(*a, {"--size", "--distortion"});
      return volume_generate(a->kind, a->out, a->seed, a->size, a->distortion);
    }
    check_output_path(a->out);  // before generating: a bad output name fails at once
    GeneratedMesh g;
    double seconds = 0;
    {  // the progress line ends before the summary line
      StageProgress progress("generate", {"generating " + a->kind, "writing " + a->out});
      const auto t0 = std::chrono::steady_clock::now();
      g = run_generator(*a);
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      progress.begin(1);
      write_mesh(g.mesh, a->out);
    }
    std::map<int, size_t> sizes;
    for (size_t e = 0; e < g.mesh.num_elements(); ++e) sizes[g.mesh.element_size(e)]++;
    std::string by_size;
    for (auto [n, count] : sizes)
      by_size += (by_size.empty() ? "" : " ") + std::to_string(n) + ":" + std::to_string(count);
    const QualitySummary q = compute_quality_stats(g.mesh, Metric::Auto, {1, 0}).total;
    char line[512];
    std::snprintf(line, sizeof line,
                  "meshsmooth: %s seed %llu: %zu nodes, %zu elements (sizes %s), quality (auto) "
                  "mean %.4f min %.4f, %zu invalid, %.2f s -> %s",
                  g.kind.c_str(), static_cast<unsigned long long>(a->seed), g.mesh.num_nodes(),
                  g.mesh.num_elements(), by_size.c_str(), q.mean, q.min, q.invalid, seconds,
                  a->out.c_str());
    std::cerr << line << "\n";
  });
}

RegisterCommand reg(setup);

}  // namespace
}  // namespace meshsmooth::cli
