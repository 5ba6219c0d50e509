// meshsmooth smooth IN -o OUT: smooth a planar mesh with SSO (default) or a baseline, optionally
// writing a JSON report (options, before/after statistics in the `stats` schema, one entry per
// cycle, the finish pass, the worst elements explained).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "app/cli/commands.h"
#include "app/cli/json_report.h"
#include "app/cli/progress.h"
#include "core/mesh/error.h"
#include "core/mesh/reorder.h"
#include "core/smoother/smoother.h"
#include "core/quality/stats.h"

namespace ms::cli {
namespace {

struct SmoothArgs {
  std::string in, out, report, pin_file;
  std::string method = "sso", variant = "default", metric = "auto", boundary = "fixed";
  std::string weights, lambda_metric, device = "cpu", reorder = "auto";
  int cycles = -1, threads = 0, guard_partial_rounds = -1;
  double tol = -1, stretch = 0.0, corner_angle = 20.0, eta = 1.0;
  bool no_guard = false, no_finish = false, no_node_search = false, no_polish = false;
  bool no_relax = false;
  bool project = true;        // surfaces
  double feature_angle = 30;  // surfaces
  double max_deviation = SmoothOptions{}.surface.max_deviation;  // surfaces
  double relax_rho = -1;
};

/// Node ids from a pin file: one 0-based id per line, `#` starts a comment, blank lines allowed.
std::vector<uint32_t> read_pin_file(const std::string& path, size_t num_nodes) {
  std::ifstream f(path);
  if (!f) throw file_error(path, 0, "cannot open pin file");
  std::vector<uint32_t> ids;
  std::string line;
  long long lineno = 0;
  while (std::getline(f, line)) {
    ++lineno;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    const size_t a = line.find_first_not_of(" \t\r");
    if (a == std::string::npos) continue;
    const size_t b = line.find_last_not_of(" \t\r");
    const std::string tok = line.substr(a, b - a + 1);
    if (tok.find_first_not_of("0123456789") != std::string::npos || tok.size() > 12)
      throw file_error(path, lineno, "not a node id (0-based, one per line): '" + tok + "'");
    const unsigned long long id = std::stoull(tok);
    if (id >= num_nodes)
      throw file_error(path, lineno,
                       "node id " + tok + " out of range (mesh has " + std::to_string(num_nodes) +
                           " nodes)");
    ids.push_back(uint32_t(id));
  }
  return ids;
}

nlohmann::json mean_min_json(const Mesh& mesh, Metric metric) {
  double mean = 0, mn = 0;
  mean_min_quality(mesh, metric, &mean, &mn);
  return {{"mean", mean}, {"min", mn}};
}

nlohmann::json options_json(const SmoothOptions& o, const SmoothOptions& eff) {
  return {{"method", method_name(o.method)},
          {"variant", variant_name(o.sso.variant)},
          {"metric", metric_name(o.metric)},
          {"stretch", eff.sso.stretch},
          {"lambda_metric", metric_name(eff.sso.lambda_metric)},
          {"weights", weight_mode_name(eff.sso.weights)},
          {"weight_eta", o.sso.weight_eta},
          {"gain_floor", o.sso.gain_floor},
          {"boundary", boundary_name(o.boundary.mode)},
          {"corner_angle_deg", o.boundary.corner_angle_deg},
          {"guard", eff.guard.enabled},
          {"guard_partial_rounds", o.guard.partial_rounds},
          {"finish", eff.passes.finish},
          {"polish", eff.passes.polish},
          {"finish_node_search", o.passes.finish_pass.node_search},
          {"finish_relax_rhos", o.passes.finish_pass.relax_rhos},
          {"cycles", o.stop.cycles},
          {"tol", eff.stop.tol},
          {"pins", o.boundary.pins.size()},
          {"project", o.surface.project},
          {"feature_angle_deg", o.surface.feature_angle_deg},
          {"max_deviation", o.surface.max_deviation}};
}

nlohmann::json cycle_json(const CycleReport& c) {
  return {{"cycle", c.cycle},        {"mean", c.mean_quality},     {"min", c.min_quality},
          {"invalid", c.invalid},    {"nodes_reset", c.nodes_reset}, {"guard_rounds", c.guard_rounds},
          {"guarded", c.guarded},    {"nodes_untangled", c.nodes_untangled},    {"max_move", c.max_move},     {"mean_move", c.mean_move},
          {"seconds", c.seconds}};
}

void run_smooth(const SmoothArgs& a) {
  SmoothOptions o;
  if (!parse_method(a.method, &o.method))
    throw MeshError("--method: unknown '" + a.method + "' (sso, getme, smart-laplace, laplace)");
  if (!parse_variant(a.variant, &o.sso.variant))
    throw MeshError("--variant: unknown '" + a.variant + "' (default, paper)");
  if (!parse_boundary(a.boundary, &o.boundary.mode))
    throw MeshError("--boundary: unknown '" + a.boundary + "' (fixed, slide)");
  auto m = parse_metric(a.metric);
  if (!m) throw MeshError("--metric: unknown '" + a.metric + "'");
  o.metric = *m;
  if (!a.lambda_metric.empty()) {
    auto lm = parse_metric(a.lambda_metric);
    if (!lm) throw MeshError("--lambda-metric: unknown '" + a.lambda_metric + "'");
    o.sso.lambda_metric = *lm;
  }
  if (!a.weights.empty() && !parse_weight_mode(a.weights, &o.sso.weights))
    throw MeshError("--weights: unknown '" + a.weights + "' (quality-gain, equal, one-minus-q)");
  if (a.cycles >= 0) o.stop.cycles = a.cycles;
  if (a.tol >= 0) o.stop.tol = a.tol;
  if (a.stretch < 0) throw MeshError("--stretch must be positive (0 = auto)");
  o.sso.stretch = a.stretch;
  o.sso.weight_eta = a.eta;
  o.boundary.corner_angle_deg = a.corner_angle;
  o.guard.enabled = !a.no_guard;
  o.passes.finish = !a.no_finish;
  o.passes.polish = !a.no_polish;
  o.passes.finish_pass.node_search = !a.no_node_search;
  if (a.relax_rho >= 0) o.passes.finish_pass.relax_rhos = {a.relax_rho};
  if (a.no_relax) o.passes.finish_pass.relax_rhos.clear();
  if (a.guard_partial_rounds >= 0) o.guard.partial_rounds = a.guard_partial_rounds;
  o.keep_history = false;
  o.surface.project = a.project;
  o.surface.feature_angle_deg = a.feature_angle;
  o.surface.max_deviation = a.max_deviation;
  if (!parse_cycle_device(a.device, &o.device))
    throw MeshError("--device: unknown '" + a.device + "' (cpu, cuda, auto)");
#ifdef _OPENMP
  if (a.threads > 0) omp_set_num_threads(a.threads);
#endif

  Mesh mesh = load_mesh_verbose(a.in);
  if (!a.pin_file.empty()) o.boundary.pins = read_pin_file(a.pin_file, mesh.num_nodes());
  const Metric metric = o.metric;
  const QualityStats before = compute_quality_stats(mesh, metric);
  nlohmann::json before_json = stats_to_json(before, mesh, metric);
  nlohmann::json both_before = {{"radius-ratio", mean_min_json(mesh, Metric::RadiusRatio)},
                                {"mean-ratio", mean_min_json(mesh, Metric::MeanRatio)}};

  // Large meshes are smoothed renumbered along a space-filling curve (core/mesh/reorder.h), so a
  // cycle's reads stay in cache whatever numbering the file has (a shuffled Table 4 size mesh
  // took 2x as long per cycle as its curve order, measured); the output, the per-element
  // qualities and the worst elements come back in the file's numbering.
  // Planar meshes only: a surface's projection and guard have their own trees.
  const bool reorder =
      mesh.dim == 2 &&
      (a.reorder == "on" || (a.reorder == "auto" && mesh.num_elements() >= 100000));
  Reordering order;
  Mesh user_mesh;
  if (reorder) {
    order = spatial_order(mesh);
    Mesh engine = apply_order(mesh, order);
    const std::vector<uint32_t> node_engine = renumbered_nodes(order);
    for (uint32_t& id : o.boundary.pins) id = node_engine[id];
    user_mesh = std::move(mesh);
    mesh = std::move(engine);
  }

  // Device cuda: throws "no CUDA device: ..." here (one line, exit 2) when there is none.
  Smoother smoother(std::move(mesh), o);
  const SmoothOptions eff = effective_options(o);
  Progress progress("smooth", uint64_t(eff.stop.cycles));
  char detail[96];
  const ProgressCallback on_cycle = [&](const CycleReport& c) {
    std::snprintf(detail, sizeof detail, "mean %.4f min %.4f invalid %zu", c.mean_quality,
                  c.min_quality, c.invalid);
    progress.update(uint64_t(c.cycle), detail);
  };
  RunReport rep = smoother.run(on_cycle);
  progress.finish();

  if (reorder) restore_positions(smoother.mesh(), order, user_mesh);
  const Mesh& result = reorder ? user_mesh : smoother.mesh();
  WriteOptions wo;
  wo.element_quality =
      reorder ? elements_to_user(smoother.qualities(), order) : smoother.qualities();
  write_mesh(result, a.out, wo);

  const QualityStats after = compute_quality_stats(result, metric);
  if (!a.report.empty()) {
    nlohmann::json j;
    j["input"] = a.in;
    j["output"] = a.out;
    j["options"] = options_json(o, eff);
    j["before"] = before_json;
    j["after"] = stats_to_json(after, result, metric);
    j["before_both_metrics"] = both_before;
    j["after_both_metrics"] = {{"radius-ratio", mean_min_json(result, Metric::RadiusRatio)},
                               {"mean-ratio", mean_min_json(result, Metric::MeanRatio)}};
    nlohmann::json cycles = nlohmann::json::array();
    for (const CycleReport& c : rep.cycles) cycles.push_back(cycle_json(c));
    j["cycles"] = cycles;
    j["device"] = {{"kind", a.device}};
    j["reordered"] = reorder;
    if (o.device != CycleDevice::Cpu) {
      const DeviceStatus& d = smoother.device_status();
      j["device"].update({{"name", d.backend},
                          {"device_ms", d.device_ms},
                          {"transfer_ms", d.transfer_ms},
                          {"cycles_on_device", d.cycles_on_device},
                          {"uploads", d.uploads},
                          {"downloads", d.downloads},
                          {"cpu_reason", d.cpu_reason}});
    }
    j["run"] = {{"cycles_run", rep.cycles.size()},      {"best_cycle", rep.best_cycle},
                {"stop_reason", rep.stop_reason},       {"initial_invalid", rep.initial_invalid},
                {"was_tangled", rep.was_tangled},       {"untangled", rep.untangled},
                {"untangled_at_cycle", rep.untangled_at_cycle}, {"finish_rounds", rep.finish_rounds},
                {"seconds", rep.seconds}};
    j["finish"] = {{"ran", rep.finished},
                   {"skipped", rep.finish.skipped},
                   {"attempts", rep.finish.attempts},
                   {"accepted", rep.finish.accepted},
                   {"sso_moves", rep.finish.sso_moves},
                   {"node_moves", rep.finish.node_moves},
                   {"min_after_climb", rep.finish.min_after_climb},
                   {"relax_steps", rep.finish.relax_steps},
                   {"relax_accepted", rep.finish.relax_accepted},
                   {"mean_before", rep.finish.mean_before},
                   {"mean_after", rep.finish.mean_after},
                   {"min_before", rep.finish.min_before},
                   {"min_after", rep.finish.min_after},
                   {"seconds", rep.finish.seconds},
                   {"stop_reason", rep.finish.stop_reason}};
    auto polish_json = [](const PolishReport& p) {
      return nlohmann::json{{"sweeps", p.sweeps},         {"moves", p.moves},
                            {"mean_before", p.mean_before}, {"mean_after", p.mean_after},
                            {"min_before", p.min_before},   {"min_after", p.min_after},
                            {"seconds", p.seconds}};
    };
    j["polish"] = polish_json(rep.polish);
    j["polish"]["ran"] = rep.polished;
    nlohmann::json worst = nlohmann::json::array();
    // Explained in the file's numbering (ids in the messages too).
    std::vector<uint8_t> movable_user;
    if (reorder) {
      movable_user.resize(result.num_nodes());
      for (size_t k = 0; k < order.node_user.size(); ++k)
        movable_user[order.node_user[k]] = smoother.movable()[k];
    }
    const std::vector<WorstElement> explained =
        reorder ? explain_worst_elements(result, movable_user, metric, 5) : smoother.explain_worst(5);
    for (const WorstElement& w : explained) {
      worst.push_back({{"element", w.element},
                       {"quality", w.quality},
                       {"nodes", w.nodes},
                       {"free_nodes", w.free_nodes},
                       {"verdict", verdict_name(w.verdict)},
                       {"ceiling", w.ceiling > -2 ? nlohmann::json(w.ceiling) : nlohmann::json()},
                       {"ceiling_exact", w.ceiling_exact},
                       {"message", w.message}});
    }
    j["worst"] = worst;
    std::ofstream f(a.report);
    if (!f) throw MeshError(a.report + ": cannot write report");
    f << j.dump(2) << "\n";
  }

  std::string tangle;
  if (rep.was_tangled)
    tangle = rep.untangled ? ", untangled at cycle " + std::to_string(rep.untangled_at_cycle)
                           : ", still tangled";
  // With a device asked for: how many cycles ran there and where the last one ran (auto and
  // tangled meshes may use the CPU).
  std::string where;
  if (o.device != CycleDevice::Cpu)
    where = ", " + std::to_string(smoother.device_status().cycles_on_device) +
            " on the device, the last on " + smoother.device_label();
  std::fprintf(
      stderr,
      "meshsmooth: smooth (%s%s): mean %.4f -> %.4f, min %.4f -> %.4f, invalid %zu -> "
      "%zu, %zu cycles%s, %.2f s%s\n",
      method_name(o.method),
      o.method == SmoothMethod::Sso ? (std::string(", ") + variant_name(o.sso.variant)).c_str()
                                    : "",
      before.total.mean, after.total.mean, before.total.min, after.total.min, rep.initial_invalid,
      rep.invalid_after, rep.cycles.size(), where.c_str(), rep.seconds, tangle.c_str());
}

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "smooth", "Smooth a planar mesh (SSO by default) or a surface mesh (SSO-QEM)");
  auto a = std::make_shared<SmoothArgs>();
  cmd->add_option("IN", a->in, "input mesh")->required();
  cmd->add_option("-o,--output", a->out, "output mesh")->required();
  cmd->add_option("--method", a->method, "sso | getme | smart-laplace | laplace (default sso)");
  cmd->add_option("--variant", a->variant,
                  "SSO variant: default (guard, finish pass) | paper (exactly eq. 3-7)");
  cmd->add_option("--cycles", a->cycles, "most cycles (default 50)");
  cmd->add_option("--tol", a->tol, "stop when a cycle gains less mean quality (default 1e-5; 0 = off)");
  cmd->add_option("--metric", a->metric,
                  "auto | radius-ratio | mean-ratio | scaled-jacobian | min-angle (default auto)");
  cmd->add_option("--stretch", a->stretch, "SSO stretch scale sigma of eq. 4 (default: 2, paper variant 1)");
  cmd->add_option("--boundary", a->boundary, "fixed | slide (default fixed)");
  cmd->add_option("--corner-angle", a->corner_angle,
                  "slide: boundary turn (degrees) above which a node is a fixed corner (20)");
  cmd->add_option("--pin-file", a->pin_file, "file of 0-based node ids to keep fixed");
  cmd->add_flag("--no-guard", a->no_guard, "SSO: no validity guard");
  cmd->add_flag("--no-finish", a->no_finish, "no worst-element pass after the cycles");
  cmd->add_option("--weights", a->weights,
                  "SSO eq. 7 weights: equal (default) | quality-gain (paper) | one-minus-q");
  cmd->add_option("--eta", a->eta, "exponent of one-minus-q weights (default 1)");
  cmd->add_option("--lambda-metric", a->lambda_metric,
                  "quality that drives the stretch of eq. 4 (default: --metric)");
  cmd->add_option("--guard-partial-rounds", a->guard_partial_rounds,
                  "guard: rounds of halfway pull-back before full resets (default 2; 0 = full)");
  cmd->add_flag("--no-polish", a->no_polish, "SSO: no mean-raising polish after the cycles");
  cmd->add_option("--relax-rho", a->relax_rho,
                  "finish pass: one relaxation step size instead of 0.03 then 0.01");
  cmd->add_flag("--no-relax", a->no_relax, "finish pass: no small-step relaxation after the climb");
  cmd->add_flag("--no-node-search", a->no_node_search,
                "finish pass: SSO moves only, no single-node optimisation");
  cmd->add_flag("--project,!--no-project", a->project,
                "surfaces: project moved nodes onto the input surface (default on)");
  cmd->add_option("--feature-angle", a->feature_angle,
                  "surfaces: dihedral angle (degrees) above which an edge is a feature line (30)")
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--max-deviation", a->max_deviation,
                  "surfaces: geometric tolerance, fraction of the mean edge length (0.0325; 0 = off)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--report", a->report, "write a JSON report here");
  cmd->add_option("--threads", a->threads, "OpenMP threads (default: all; results identical)");
  cmd->add_option("--reorder", a->reorder,
                  "auto | on | off: smooth in a space-filling-curve numbering, output in the "
                  "file's (auto: from 100000 elements)")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  cmd->add_option("--device", a->device,
                  "cpu | cuda | auto: SSO cycles on the CUDA GPU, finish pass on the CPU "
                  "(default cpu; cuda without a GPU: exit 2, 'no CUDA device: ...'; auto: the GPU "
                  "when present)")
      ->check(CLI::IsMember({"cpu", "cuda", "auto"}));
  cmd->callback([a] { run_smooth(*a); });
}

RegisterCommand reg(setup);

}  // namespace
}  // namespace ms::cli
