#include "core/smoother/option_table.h"

#include <charconv>
#include <cmath>
#include <cstdint>

namespace meshsmooth {

namespace {

/// The shortest text that reads back to the same double, fixed notation on a tie (1e-05, 0.0325,
/// 180).
std::string real_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string_view trimmed(std::string_view s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string_view::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

/// Splits a list on commas and blanks (empty items dropped).
std::vector<std::string_view> list_items(std::string_view s) {
  std::vector<std::string_view> items;
  size_t i = 0;
  while (i < s.size()) {
    const size_t end = s.find_first_of(", \t", i);
    const size_t stop = end == std::string_view::npos ? s.size() : end;
    if (stop > i) items.push_back(s.substr(i, stop - i));
    i = stop + 1;
  }
  return items;
}

template <class T>
bool parse_whole(std::string_view s, T* out) {
  s = trimmed(s);
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

/// What a real of a row (Real, or a RealList item) is checked against.
struct RealBounds {
  std::string key;
  double min = 0, max = 0;
  bool min_exclusive = false;

  std::string text() const {
    return std::string(min_exclusive ? "(" : "[") + real_text(min) + ", " + real_text(max) + "]";
  }
  /// Parses one real: "" or the error.
  std::string parse(std::string_view s, double* out) const {
    double v = 0;
    if (!parse_whole(s, &v) || !std::isfinite(v))
      return key + ": '" + std::string(s) + "' is not a number in " + text();
    if (!((min_exclusive ? v > min : v >= min) && v <= max))
      return key + ": " + real_text(v) + " is outside " + text();
    *out = v;
    return "";
  }
};

OptionInfo make_row(std::string key, OptionType type, std::string help) {
  OptionInfo row;
  row.key = std::move(key);
  row.type = type;
  row.help = std::move(help);
  return row;
}

/// A Real or RealList row with its bounds.
OptionInfo bounded_row(std::string key, OptionType type, std::string help,
                       const RealBounds& bounds) {
  OptionInfo row = make_row(std::move(key), type, std::move(help));
  row.min = bounds.min;
  row.max = bounds.max;
  row.min_exclusive = bounds.min_exclusive;
  return row;
}

template <class Access>
OptionInfo flag_row(std::string key, std::string help, Access access) {
  OptionInfo row = make_row(std::move(key), OptionType::Flag, std::move(help));
  row.get = [access](const SmoothOptions& o) -> std::string { return access(o) ? "on" : "off"; };
  row.set = [access, key = row.key](SmoothOptions& o, std::string_view text) -> std::string {
    const std::string_view t = trimmed(text);
    if (t == "on" || t == "true" || t == "1") return access(o) = true, "";
    if (t == "off" || t == "false" || t == "0") return access(o) = false, "";
    return key + ": '" + std::string(text) + "' is not on or off";
  };
  return row;
}

template <class Access>
OptionInfo int_row(std::string key, std::string help, Access access, int min, int max) {
  OptionInfo row = make_row(std::move(key), OptionType::Int, std::move(help));
  row.min = min;
  row.max = max;
  row.get = [access](const SmoothOptions& o) { return std::to_string(access(o)); };
  row.set = [access, key = row.key, min, max, range = bounds_text(row)](SmoothOptions& o,
                                                                        std::string_view text) {
    long long v = 0;
    if (!parse_whole(text, &v))
      return key + ": '" + std::string(text) + "' is not an integer in " + range;
    if (v < min || v > max) return key + ": " + std::to_string(v) + " is outside " + range;
    access(o) = int(v);
    return std::string();
  };
  return row;
}

template <class Access>
OptionInfo real_row(std::string key, std::string help, Access access, double min, double max,
                    bool min_exclusive = false) {
  const RealBounds bounds{key, min, max, min_exclusive};
  OptionInfo row = bounded_row(std::move(key), OptionType::Real, std::move(help), bounds);
  row.get = [access](const SmoothOptions& o) { return real_text(access(o)); };
  row.set = [access, bounds](SmoothOptions& o, std::string_view text) {
    double v = 0;
    std::string error = bounds.parse(text, &v);
    if (error.empty()) access(o) = v;
    return error;
  };
  return row;
}

/// A choice among `values`, named by `name`.
template <class E, class Access>
OptionInfo choice_row(std::string key, std::string help, Access access, const char* (*name)(E),
                      std::vector<E> values) {
  OptionInfo row = make_row(std::move(key), OptionType::Choice, std::move(help));
  std::string all;
  for (E v : values) {
    row.choices.push_back(name(v));
    all += (all.empty() ? "" : ", ") + row.choices.back();
  }
  row.get = [access, name](const SmoothOptions& o) { return std::string(name(access(o))); };
  row.set = [access, name, values, all, key = row.key](SmoothOptions& o, std::string_view text) {
    const std::string_view t = trimmed(text);
    for (E v : values)
      if (t == name(v)) return access(o) = v, std::string();
    return key + ": unknown '" + std::string(text) + "' (" + all + ")";
  };
  return row;
}

template <class Access>
OptionInfo node_list_row(std::string key, std::string help, Access access) {
  OptionInfo row = make_row(std::move(key), OptionType::NodeList, std::move(help));
  row.get = [access](const SmoothOptions& o) {
    std::string s;
    for (uint32_t id : access(o)) s += (s.empty() ? "" : ",") + std::to_string(id);
    return s;
  };
  row.set = [access, key = row.key](SmoothOptions& o, std::string_view text) {
    std::vector<uint32_t> ids;
    for (std::string_view item : list_items(text)) {
      uint32_t id = 0;
      if (!parse_whole(item, &id))
        return key + ": '" + std::string(item) + "' is not a node id (0-based, comma-separated)";
      ids.push_back(id);
    }
    access(o) = std::move(ids);
    return std::string();
  };
  return row;
}

template <class Access>
OptionInfo real_list_row(std::string key, std::string help, Access access, double min, double max,
                         bool min_exclusive) {
  const RealBounds bounds{key, min, max, min_exclusive};
  OptionInfo row = bounded_row(std::move(key), OptionType::RealList, std::move(help), bounds);
  row.get = [access](const SmoothOptions& o) {
    std::string s;
    for (double v : access(o)) s += (s.empty() ? "" : ",") + real_text(v);
    return s;
  };
  row.set = [access, bounds](SmoothOptions& o, std::string_view text) {
    std::vector<double> values;
    for (std::string_view item : list_items(text)) {
      double v = 0;
      std::string error = bounds.parse(item, &v);
      if (!error.empty()) return error;
      values.push_back(v);
    }
    access(o) = std::move(values);
    return std::string();
  };
  return row;
}

/// A numeric row whose editor slider spans [lo, hi] rather than all its bounds.
OptionInfo slider_span(OptionInfo row, double lo, double hi) {
  row.slider_min = lo;
  row.slider_max = hi;
  return row;
}

OptionInfo rebuilding(OptionInfo row) {
  row.rebuilds_constraints = true;
  return row;
}

const std::vector<Metric> kMetrics{Metric::Auto, Metric::RadiusRatio, Metric::MeanRatio,
                                   Metric::ScaledJacobian, Metric::MinAngle};

std::vector<OptionInfo> build_table() {
  // Each accessor is a generic lambda, so that one serves the const read and the write.
  std::vector<OptionInfo> t{
      choice_row("method", "smoothing method", [](auto& o) -> auto& { return o.method; },
                 method_name,
                 {SmoothMethod::Sso, SmoothMethod::Getme, SmoothMethod::SmartLaplace,
                  SmoothMethod::Laplace}),
      rebuilding(choice_row("variant",
                            "SSO variant: default (guard, finish pass) or paper (exactly eq. 3-7)",
                            [](auto& o) -> auto& { return o.sso.variant; }, variant_name,
                            {SsoVariant::Default, SsoVariant::Paper})),
      choice_row(
          "metric", "quality measured, reported and raised (auto: radius ratio for triangles)",
          [](auto& o) -> auto& { return o.metric; }, metric_name, kMetrics),
      int_row(
          "cycles", "most cycles", [](auto& o) -> auto& { return o.stop.cycles; }, 0, 100000),
      real_row(
          "tol", "stop once a cycle gains less mean quality (0 = run every cycle)",
          [](auto& o) -> auto& { return o.stop.tol; }, 0.0, 1.0),
      slider_span(real_row(
                      "stretch", "SSO stretch scale sigma of eq. 4 (0 = auto: 2, paper variant 1)",
                      [](auto& o) -> auto& { return o.sso.stretch; }, 0.0, 100.0),
                  0.0, 4.0),
      choice_row(
          "lambda-metric", "quality that drives the stretch of eq. 4 (auto: the metric)",
          [](auto& o) -> auto& { return o.sso.lambda_metric; }, metric_name, kMetrics),
      choice_row("weights", "SSO eq. 7 weights (the paper variant: quality-gain)",
                 [](auto& o) -> auto& { return o.sso.weights; }, weight_mode_name,
                 {WeightMode::QualityGain, WeightMode::Equal, WeightMode::OneMinusQ}),
      real_row(
          "eta", "exponent of the one-minus-q weights", [](auto& o) -> auto& { return o.sso.eta; },
          0.0, 100.0),
      real_row(
          "gain-floor", "least eq. 7 weight", [](auto& o) -> auto& { return o.sso.gain_floor; },
          0.0, 1.0, true),
      flag_row(
          "guard", "SSO validity guard (default variant)",
          [](auto& o) -> auto& { return o.guard.enabled; }),
      int_row(
          "guard-partial-rounds", "guard: halfway pull-backs before a full reset",
          [](auto& o) -> auto& { return o.guard.partial_rounds; }, 0, 100),
      rebuilding(choice_row("boundary", "boundary nodes fixed, or sliding along the boundary",
                            [](auto& o) -> auto& { return o.boundary.mode; }, boundary_name,
                            {BoundaryMode::Fixed, BoundaryMode::Slide})),
      rebuilding(real_row(
          "corner-angle",
          "--slide-group: curve turn (degrees) above which a node is a fixed corner",
          [](auto& o) -> auto& { return o.boundary.corner_angle_deg; }, 0.0, 180.0)),
      rebuilding(node_list_row(
          "pins", "pinned nodes, 0-based ids (besides the mesh's own)",
          [](auto& o) -> auto& { return o.boundary.pins; })),
      rebuilding(flag_row(
          "hold-interfaces", "nodes between different physical groups (materials) stay fixed",
          [](auto& o) -> auto& { return o.boundary.hold_interfaces; })),
      flag_row(
          "project", "surfaces: project moved nodes onto the input surface",
          [](auto& o) -> auto& { return o.surface.project; }),
      rebuilding(real_row(
          "feature-angle", "surfaces: dihedral angle (degrees) above which an edge is a feature",
          [](auto& o) -> auto& { return o.surface.feature_angle_deg; }, 0.0, 180.0)),
      rebuilding(real_row(
          "feature-min-quality",
          "surfaces: element normals judged for features from this radius ratio up",
          [](auto& o) -> auto& { return o.surface.feature_min_quality; }, 0.0, 1.0)),
      rebuilding(int_row(
          "feature-min-chain",
          "surfaces: fewest edges in a detected feature line (1: no chain rules at all)",
          [](auto& o) -> auto& { return o.surface.feature_min_chain; }, 1, 1000)),
      slider_span(real_row(
                      "max-deviation", "surfaces: geometric tolerance, mean edge lengths (0 = off)",
                      [](auto& o) -> auto& { return o.surface.max_deviation; }, 0.0, 10.0),
                  0.0, 0.2),
      flag_row(
          "finish", "worst-element pass after the cycles",
          [](auto& o) -> auto& { return o.passes.finish; }),
      flag_row(
          "polish", "SSO: mean-raising polish after the finish pass",
          [](auto& o) -> auto& { return o.passes.polish; }),
      int_row(
          "finish-rounds", "rounds of (finish pass, polish) while the minimum rises",
          [](auto& o) -> auto& { return o.passes.rounds; }, 1, 100),
      flag_row(
          "node-search", "finish pass: single-node optimisation besides the SSO moves",
          [](auto& o) -> auto& { return o.passes.finish_pass.node_search; }),
      flag_row(
          "relax", "finish pass: small-step relaxation after the climb",
          [](auto& o) -> auto& { return o.passes.finish_pass.relax; }),
      real_list_row(
          "relax-rho", "finish pass: the relaxation's step sizes, one phase each",
          [](auto& o) -> auto& { return o.passes.finish_pass.relax_rhos; }, 0.0, 1.0, true),
      choice_row("device", "where the SSO cycles run (cuda without a GPU: an error)",
                 [](auto& o) -> auto& { return o.device; }, cycle_device_name,
                 {CycleDevice::Cpu, CycleDevice::Cuda, CycleDevice::Auto}),
  };
  const SmoothOptions defaults;
  for (OptionInfo& row : t) {
    row.default_value = row.get(defaults);
    if (row.slider_min == row.slider_max) row.slider_min = row.min, row.slider_max = row.max;
  }
  return t;
}

}  // namespace

const std::vector<OptionInfo>& option_table() {
  static const std::vector<OptionInfo> table = build_table();
  return table;
}

const OptionInfo* find_option(std::string_view key) {
  for (const OptionInfo& row : option_table())
    if (row.key == key) return &row;
  return nullptr;
}

std::string set_option(SmoothOptions& o, std::string_view key, std::string_view value) {
  const OptionInfo* row = find_option(key);
  if (!row) return "unknown option '" + std::string(key) + "'";
  return row->set(o, value);
}

std::string bounds_text(const OptionInfo& row) {
  if (row.type == OptionType::Int)
    return "[" + std::to_string(int(row.min)) + ", " + std::to_string(int(row.max)) + "]";
  return RealBounds{row.key, row.min, row.max, row.min_exclusive}.text();
}

std::string option_value(const SmoothOptions& o, std::string_view key) {
  const OptionInfo* row = find_option(key);
  return row ? row->get(o) : std::string();
}

std::string validate(const SmoothOptions& o) {
  // Each value read back through its row's parser: the bounds are checked in one place.
  SmoothOptions scratch = o;
  for (const OptionInfo& row : option_table()) {
    std::string error = row.set(scratch, row.get(o));
    if (!error.empty()) return error;
  }
  return "";
}

bool constraints_change(const SmoothOptions& from, const SmoothOptions& to) {
  for (const OptionInfo& row : option_table())
    if (row.rebuilds_constraints && row.get(from) != row.get(to)) return true;
  return false;
}

}  // namespace meshsmooth
