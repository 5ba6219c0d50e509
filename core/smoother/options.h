// The Smoother's options, nested by concern: the SSO cycle, the validity guard, which nodes may
// move (boundary, pins), surfaces, the stopping rule and the passes after the cycles. Each value
// has one name (the field, and its key in core/smoother/option_table.h). Measured figures behind
// the defaults: docs/tuning.md, section Options.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/passes/finish.h"
#include "core/passes/polish.h"
#include "core/planar/sso.h"
#include "core/quality/quality.h"

namespace meshsmooth {

enum class SmoothMethod { Sso, Getme, SmartLaplace, Laplace };
enum class SsoVariant {
  Default,  ///< the measured pipeline: guard, chosen weights, finish pass (docs/engine.md)
  Paper,    ///< exactly eq. 3-7: quality-gain weights, no guard, no finish pass
};
enum class BoundaryMode { Fixed, Slide };
/// Where the planar SSO cycles run (docs/gpu.md).
enum class CycleDevice {
  Cpu,   ///< here, on all cores
  Cuda,  ///< on the CUDA device; the Smoother throws MeshError when there is none, or when the
         ///< options are not supported there (slide boundary, a metric the device lacks, ...)
  Auto,  ///< the CUDA device when one is present and the options are supported, else the CPU
};

const char* method_name(SmoothMethod m);    ///< "sso", "getme", "smart-laplace", "laplace"
const char* variant_name(SsoVariant v);     ///< "default", "paper"
const char* boundary_name(BoundaryMode b);  ///< "fixed", "slide"
bool parse_method(const std::string& s, SmoothMethod* out);
bool parse_variant(const std::string& s, SsoVariant* out);
bool parse_boundary(const std::string& s, BoundaryMode* out);
const char* cycle_device_name(CycleDevice d);  ///< "cpu", "cuda", "auto"
bool parse_cycle_device(const std::string& s, CycleDevice* out);
bool parse_weight_mode(const std::string& s, WeightMode* out);

/// The SSO cycle (eq. 3-7).
struct SsoOptions {
  SsoVariant variant = SsoVariant::Default;
  /// Stretch scale sigma of eq. 4, lambda = stretch (1 - q) l. 0 = auto: 1 for the paper variant
  /// (the paper), 2 for the default (higher minimum and mean, measured).
  double stretch = 0.0;
  /// The q that drives lambda in eq. 4. Auto = SmoothOptions::metric (the paper).
  Metric lambda_metric = Metric::Auto;
  /// eq. 7 weights of the default variant (the paper variant: QualityGain). Equal: it measured
  /// better than the paper's gain weights on every mesh of docs/results.md.
  WeightMode weights = WeightMode::Equal;
  double eta = 1.0;          ///< exponent of the OneMinusQ weights (1)
  double gain_floor = 1e-6;  ///< least eq. 7 weight (1e-6; see SsoCycleParams::gain_floor)
};

/// The validity guard (SSO, default variant): from the first valid state on, no cycle may make an
/// element invalid; the nodes of one that would are pulled back, halfway first, then fully.
struct GuardOptions {
  bool enabled = true;  ///< on; off in the paper variant (while tangled, cycles run unguarded)
  /// Halfway pull-backs before a full reset (2): a full reset freezes a node cycle after cycle.
  int partial_rounds = 2;
};

/// Which nodes may move, besides the mesh's own pins.
struct BoundaryOptions {
  BoundaryMode mode = BoundaryMode::Fixed;  ///< fixed, as in the paper; slide: along the boundary
  /// slide_edges: a curve node where the curve turns by more than this (degrees, 20) stays fixed,
  /// so corners stay and a curve's sampling (turns of a few degrees) slides; the boundary slides
  /// only where straight, so the domain keeps its shape (core/planar/boundary.h).
  double corner_angle_deg = 20.0;
  std::vector<uint32_t> pins;  ///< pinned nodes (0-based ids) in addition to mesh.pinned
  /// Planar: curves whose nodes slide along them, whatever `mode` (node pairs, flattened, 0-based;
  /// `--slide-group`): a Gmsh physical curve on the boundary or a material interface keeps its
  /// nodes on its original polyline; its ends and corners stay (core/planar/boundary.h).
  std::vector<uint32_t> slide_edges;
  /// Nodes between elements of different physical groups (material interfaces) are held fixed,
  /// like boundary nodes, also when the boundary slides (on; core/mesh/material_interface.h).
  bool hold_interfaces = true;
};

/// Whether any node may slide: the boundary in slide mode, or given curves.
inline bool any_slides(const BoundaryOptions& b) {
  return b.mode == BoundaryMode::Slide || !b.slide_edges.empty();
}

/// Surface meshes (dim 3; core/surface/sso_surface.h).
struct SurfaceOptions {
  /// Project each moved node back onto the surface as loaded (on; off in the paper variant,
  /// which has only eq. 8-10's quadric control).
  bool project = true;
  /// Edges sharper than this dihedral angle (degrees, 45; at 30 the scanned bunny's rough patches
  /// froze its worst elements) are feature lines, along which nodes slide.
  double feature_angle_deg = 45.0;
  /// Element normals are trusted at this radius ratio or more (0.1; 0 = all): a sliver's normal
  /// is noise; its edges are judged with the trusted normals behind it (FeatureOptions).
  double feature_min_quality = 0.1;
  /// Detected feature edges count only in chains of at least this many edges (3; 1 = all).
  int feature_min_chain = 3;
  /// Feature edges the user gives (node id pairs, flattened; `--feature-edges FILE`).
  std::vector<uint32_t> feature_edges;
  /// Geometric tolerance: the largest two-sided Hausdorff distance from the input, as `compare`
  /// measures it, in input mean edge lengths (0.05; 0 = off; off in the paper variant).
  double max_deviation = 0.05;
};

/// When run() stops.
struct StopOptions {
  /// Most cycles (50): SSO's mean quality settles in 10-20 cycles (paper 3.4); the rest is
  /// margin for untangling.
  int cycles = 50;
  /// Stop once a valid cycle gains less mean quality than this (1e-5; 0 = run every cycle).
  /// Surfaces use at least kSurfaceTol, GETMe at least 1e-4.
  double tol = 1e-5;
};

/// The passes after the cycles (SSO default variant; GETMe has its own finish).
struct PassOptions {
  /// Worst-element pass (SSO: core/passes/finish.h; GETMe: its sequential pass): lifts the minimum.
  bool finish = true;
  /// Mean-raising polish after the finish pass (core/passes/polish.h; planar SSO only).
  bool polish = true;
  /// Rounds of (finish, polish) at most (3), repeated while a round lifts the minimum by more
  /// than 1e-4: the polish moves nodes off the plateaus where the finish pass stalled.
  int rounds = 3;
  FinishOptions finish_pass;  ///< the finish pass's own options (metric, stretch: the parent's)
  PolishOptions polish_pass;  ///< the polish's own options (metric, stretch: the parent's)
};

struct SmoothOptions {
  SmoothMethod method = SmoothMethod::Sso;
  /// Quality measured, reported, and used by the stopping rule, the SSO weights and the passes.
  /// Auto: radius ratio for triangles, mean ratio otherwise (GETMe always uses the mean ratio).
  Metric metric = Metric::Auto;
  SsoOptions sso;
  GuardOptions guard;
  BoundaryOptions boundary;
  SurfaceOptions surface;
  StopOptions stop;
  PassOptions passes;
  /// A position snapshot after every step, for undo and jump to cycle (on). Memory: one copy of
  /// the positions per cycle; with a device, one download per cycle.
  bool keep_history = true;
  /// Where the planar SSO cycles run (cpu). On a device the passes, and the cycles that may need
  /// the untangling node search (unguarded default-variant cycles), still run on the CPU.
  CycleDevice device = CycleDevice::Cpu;
};

/// The options as they act: lambda metric and stretch resolved; the paper variant forces
/// quality-gain weights, lambda by the same metric, no guard, no polish and no finish pass.
SmoothOptions effective_options(const SmoothOptions& options);
/// The eq. 3-7 parameters of a cycle under `effective` (effective_options()): metric, lambda
/// metric, stretch, eq. 7 weights.
SsoCycleParams sso_cycle_params(const SmoothOptions& effective);

}  // namespace meshsmooth
