// The JSON form of quality statistics, shared by `meshsmooth stats --json` and the before/after
// statistics of `meshsmooth smooth`'s report. The schema is stable and documented field by field
// in docs/cli-stats.md: change it only by adding fields.
#pragma once
#include <nlohmann/json.hpp>

#include "core/mesh/mesh.h"
#include "core/quality/quality.h"
#include "core/quality/stats.h"

namespace ms::cli {

/// {"nodes", "elements", "metric", "quality": {"mean", "min", "max", "invalid"},
///  "by_size": {"3": {"count", "mean", "min", "max", "invalid"}, ...},
///  "histogram": {"edges": [...], "counts": [...], "invalid": N}, "worst": [element indices]}.
/// Mean, min and max of an empty set are null.
nlohmann::json stats_to_json(const QualityStats& stats, const Mesh& mesh, Metric metric);

}  // namespace ms::cli
