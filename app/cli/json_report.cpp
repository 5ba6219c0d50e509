#include "app/cli/json_report.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include "core/smoother/option_table.h"

namespace meshsmooth::cli {

namespace {

// NaN (the mean of an empty set) has no JSON number: it is written as null.
nlohmann::json number(double v) {
  return std::isnan(v) ? nlohmann::json() : nlohmann::json(v);
}

/// A real from the option table's text form (the shortest that reads back to the same double).
double real_value(const std::string& text) {
  double v = 0;
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}

nlohmann::json summary_fields(const QualitySummary& s) {
  return {{"mean", number(s.mean)},
          {"min", number(s.min)},
          {"max", number(s.max)},
          {"invalid", s.invalid}};
}

}  // namespace

nlohmann::json stats_to_json(const QualityStats& stats, const Mesh& mesh, Metric metric) {
  nlohmann::json by_size = nlohmann::json::object();
  for (const auto& [size, s] : stats.by_size) {
    nlohmann::json entry = summary_fields(s);
    entry["count"] = s.count;
    by_size[std::to_string(size)] = entry;
  }
  return {{"nodes", mesh.num_nodes()},
          {"elements", mesh.num_elements()},
          {"metric", metric_name(metric)},
          {"quality", summary_fields(stats.total)},
          {"by_size", by_size},
          {"histogram",
           {{"edges", stats.edges},
            {"counts", stats.total.histogram},
            {"invalid", stats.total.invalid}}},
          {"worst", stats.total.worst}};
}

nlohmann::json options_to_json(const SmoothOptions& options) {
  nlohmann::json j = nlohmann::json::object();
  for (const OptionInfo& row : option_table()) {
    const std::string text = row.get(options);
    switch (row.type) {
      case OptionType::Flag:
        j[row.key] = text == "on";
        break;
      case OptionType::Int:
        j[row.key] = std::stoll(text);
        break;
      case OptionType::Real:
        j[row.key] = real_value(text);
        break;
      case OptionType::Choice:
        j[row.key] = text;
        break;
      case OptionType::NodeList:
      case OptionType::RealList: {
        nlohmann::json items = nlohmann::json::array();
        for (size_t a = 0; a < text.size();) {
          const size_t b = std::min(text.find(',', a), text.size());
          const std::string item = text.substr(a, b - a);
          if (row.type == OptionType::NodeList)
            items.push_back(std::stoull(item));
          else
            items.push_back(real_value(item));
          a = b + 1;
        }
        j[row.key] = items;
        break;
      }
    }
  }
  return j;
}

nlohmann::json both_metrics_json(const Mesh& mesh) {
  nlohmann::json j;
  for (Metric m : {Metric::RadiusRatio, Metric::MeanRatio}) {
    double mean = 0, min = 0;
    mean_min_quality(mesh, m, &mean, &min);
    j[metric_name(m)] = {{"mean", mean}, {"min", min}};
  }
  return j;
}

namespace {

nlohmann::json cycle_json(const CycleReport& c) {
  return {{"cycle", c.cycle},
          {"mean", c.mean_quality},
          {"min", c.min_quality},
          {"invalid", c.invalid},
          {"nodes_reset", c.nodes_reset},
          {"guard_rounds", c.guard_rounds},
          {"guarded", c.guarded},
          {"nodes_untangled", c.nodes_untangled},
          {"max_move", c.max_move},
          {"mean_move", c.mean_move},
          {"seconds", c.seconds}};
}

nlohmann::json worst_json(const WorstElement& w) {
  return {{"element", w.element},
          {"quality", w.quality},
          {"nodes", w.nodes},
          {"free_nodes", w.free_nodes},
          {"verdict", verdict_name(w.verdict)},
          {"ceiling", w.ceiling > -2 ? nlohmann::json(w.ceiling) : nlohmann::json()},
          {"ceiling_exact", w.ceiling_exact},
          {"message", w.message}};
}

}  // namespace

nlohmann::json smooth_report_json(const SmoothReport& r) {
  const RunReport& run = *r.run;
  nlohmann::json j;
  j["input"] = r.input;
  j["output"] = r.output;
  j["options"] = options_to_json(r.effective);
  j["before"] = r.before;
  j["after"] = r.after;
  j["before_both_metrics"] = r.before_both;
  j["after_both_metrics"] = r.after_both;
  nlohmann::json cycles = nlohmann::json::array();
  for (const CycleReport& c : run.cycles) cycles.push_back(cycle_json(c));
  j["cycles"] = cycles;
  j["device"] = {{"kind", r.device_kind}};
  j["reordered"] = r.reordered;
  j["path"] = r.planar ? "planar" : "surface";
  if (r.planar)  // + 0.0 writes -0 as 0
    j["plane_normal"] = {r.plane_normal.x + 0.0, r.plane_normal.y + 0.0, r.plane_normal.z + 0.0};
  if (r.device) {
    const DeviceStatus& d = *r.device;
    j["device"].update({{"name", d.backend},
                        {"device_ms", d.device_ms},
                        {"transfer_ms", d.transfer_ms},
                        {"cycles_on_device", d.cycles_on_device},
                        {"uploads", d.uploads},
                        {"downloads", d.downloads},
                        {"cpu_reason", d.cpu_reason}});
  }
  j["run"] = {{"cycles_run", run.cycles.size()},
              {"best_cycle", run.best_cycle},
              {"stop_reason", run.stop_reason},
              {"initial_invalid", run.initial_invalid},
              {"was_tangled", run.was_tangled},
              {"untangled", run.untangled},
              {"untangled_at_cycle", run.untangled_at_cycle},
              {"finish_rounds", run.finish_rounds},
              {"seconds", run.seconds}};
  const FinishReport& f = run.finish;
  j["finish"] = {{"ran", run.finished},          {"skipped", f.skipped},
                 {"attempts", f.attempts},       {"evaluations", f.evaluations},
                 {"accepted", f.accepted},       {"sso_moves", f.sso_moves},
                 {"node_moves", f.node_moves},   {"min_after_climb", f.min_after_climb},
                 {"relax_steps", f.relax_steps}, {"relax_accepted", f.relax_accepted},
                 {"mean_before", f.mean_before}, {"mean_after", f.mean_after},
                 {"min_before", f.min_before},   {"min_after", f.min_after},
                 {"seconds", f.seconds},         {"stop_reason", f.stop_reason}};
  const PolishReport& p = run.polish;
  j["polish"] = {{"sweeps", p.sweeps},           {"moves", p.moves},
                 {"mean_before", p.mean_before}, {"mean_after", p.mean_after},
                 {"min_before", p.min_before},   {"min_after", p.min_after},
                 {"seconds", p.seconds},         {"ran", run.polished}};
  const ToleranceReport& t = run.tolerance;
  j["tolerance"] = {{"ran", t.ran},
                    {"rounds", t.rounds},
                    {"elements_over", t.elements_over},
                    {"nodes_pulled_back", t.nodes_pulled_back},
                    {"repair_moves", t.repair_moves},
                    {"elements_left", t.elements_left},
                    {"seconds", t.seconds}};
  nlohmann::json worst = nlohmann::json::array();
  for (const WorstElement& w : r.worst) worst.push_back(worst_json(w));
  j["worst"] = worst;
  return j;
}

}  // namespace meshsmooth::cli
