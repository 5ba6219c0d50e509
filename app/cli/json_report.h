// The JSON documents of the CLI: quality statistics (`meshsmooth stats --json`, and the
// before/after statistics of a smooth report; a stable schema, documented field by field in
// docs/cli-stats.md: change it only by adding fields) and the report of `meshsmooth smooth
// --report` (docs/engine.md), whose options block is built from the option table.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/passes/explain.h"
#include "core/quality/quality.h"
#include "core/quality/stats.h"
#include "core/smoother/smoother.h"

namespace meshsmooth::cli {

/// {"nodes", "elements", "metric", "quality": {"mean", "min", "max", "invalid"},
///  "by_size": {"3": {"count", "mean", "min", "max", "invalid"}, ...},
///  "histogram": {"edges": [...], "counts": [...], "invalid": N}, "worst": [element indices]}.
/// Mean, min and max of an empty set are null.
nlohmann::json stats_to_json(const QualityStats& stats, const Mesh& mesh, Metric metric);

/// One member per row of the option table (core/smoother/option_table.h), its key the row's
/// key, its value typed: flags true / false, integers, reals, choices as their names, lists as
/// arrays.
nlohmann::json options_to_json(const SmoothOptions& options);

/// {"radius-ratio": {"mean", "min"}, "mean-ratio": {"mean", "min"}} of `mesh`.
nlohmann::json both_metrics_json(const Mesh& mesh);

/// What a smooth report says, gathered by `meshsmooth smooth`.
struct SmoothReport {
  std::string input, output;
  SmoothOptions effective;                 ///< the options as they acted (effective_options())
  nlohmann::json before, after;            ///< stats_to_json of the input and of the result
  nlohmann::json before_both, after_both;  ///< both_metrics_json of the input and the result
  const RunReport* run = nullptr;
  std::string device_kind;               ///< the --device asked for
  const DeviceStatus* device = nullptr;  ///< where the cycles ran; null for device cpu
  bool reordered = false;
  std::vector<WorstElement> worst;  ///< explained, in the file's numbering
  bool planar = true;               ///< the path taken: planar SSO or the surface's
  Vec3 plane_normal{0, 0, 1};       ///< planar: the normal of the mesh's plane, in space
};

/// {"input", "output", "options", "before", "after", "before_both_metrics",
///  "after_both_metrics", "cycles": [...], "device", "reordered", "path" ("planar" or "surface"),
///  "plane_normal" ([x, y, z], planar only), "run", "finish", "polish", "worst": [...]}.
nlohmann::json smooth_report_json(const SmoothReport& report);

}  // namespace meshsmooth::cli
