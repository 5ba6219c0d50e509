// meshsmooth smooth IN -o OUT: smooth a planar mesh with SSO (default) or a baseline, optionally
// writing a JSON report (options, before/after statistics in the `stats` schema, one entry per
// cycle, the finish pass, the worst elements explained).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#ifdef _OPENMP
#include <omp.h>
#include <sys/stat.h>
#endif

#include "app/cli/commands.h"
#include "app/cli/json_report.h"
#include "app/cli/option_flags.h"
#include "app/cli/output_flags.h"
#include "app/cli/progress.h"
#include "app/cli/volume_commands.h"
#include "core/io/atomic_file.h"
#include "core/io/node_attributes.h"
#include "core/mesh/error.h"
#include "core/mesh/physical_group.h"
#include "core/quality/stats.h"
#include "core/smoother/smoother.h"
#include "core/smoother/user_order.h"

namespace meshsmooth::cli {
namespace {

/// The smooth subcommand's own arguments; the smoothing options come from OptionFlags.
struct SmoothArgs {
  std::string in, out, report, pin_file, feature_edges_file;
  std::string reorder = "auto";
  std::vector<std::string> pin_groups;    ///< Gmsh physical groups, by name or tag
  std::vector<std::string> slide_groups;  ///< physical curves whose nodes slide along them
  std::string pin_tags;                   ///< a file of Gmsh node tags, or a list "7,12,40"
  int threads = 0;
  bool progress = false;     ///< --progress: the progress line always, every stage at once
  bool no_progress = false;  ///< --no-progress: never
};

/// The lines of a list file (pins, feature edges) that say something: `#` starts a comment,
/// surrounding blanks are dropped, blank lines skipped. Each with its 1-based line number.
std::vector<std::pair<long long, std::string>> read_list_lines(const std::string& path,
                                                               const char* what) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw file_error(path, 0, std::string("is not a regular file, so not a ") + what);
  std::ifstream f(path);
  if (!f) throw file_error(path, 0, std::string("cannot open ") + what);
  std::vector<std::pair<long long, std::string>> lines;
  std::string line;
  long long lineno = 0;
  while (std::getline(f, line)) {
    ++lineno;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    const size_t a = line.find_first_not_of(" \t\r");
    if (a == std::string::npos) continue;
    const size_t b = line.find_last_not_of(" \t\r");
    lines.emplace_back(lineno, line.substr(a, b - a + 1));
  }
  return lines;
}

/// `text` as an error message may show it: at most 40 characters, anything but printable ASCII
/// as \xHH (a pin file may hold a 10 MB line of junk).
std::string quoted_excerpt(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  if (text.size() > 40) out += "... (" + std::to_string(text.size()) + " characters)";
  return "'" + out + "'";
}

/// A 0-based node id below num_nodes, else an error naming the file and line; `form` says what
/// the line should hold.
uint32_t parse_node_id(const std::string& path, long long lineno, const std::string& tok,
                       size_t num_nodes, const char* form) {
  if (tok.find_first_not_of("0123456789") != std::string::npos || tok.size() > 12)
    throw file_error(path, lineno,
                     std::string("not a node id (") + form + "): " + quoted_excerpt(tok));
  const unsigned long long id = std::stoull(tok);
  if (id >= num_nodes)
    throw file_error(
        path, lineno,
        "node id " + tok + " out of range (mesh has " + std::to_string(num_nodes) + " nodes)");
  return uint32_t(id);
}

using ListLines = std::vector<std::pair<long long, std::string>>;

/// Node ids from the lines of a pin file: one 0-based id per line.
std::vector<uint32_t> pin_file_ids(const std::string& path, const ListLines& lines,
                                   size_t num_nodes) {
  std::vector<uint32_t> ids;
  for (const auto& [lineno, text] : lines)
    ids.push_back(parse_node_id(path, lineno, text, num_nodes, "0-based, one per line"));
  return ids;
}

/// Whether a --pin-tags argument is a list of tags ("7,12,40": digits, commas and blanks only)
/// rather than the name of a file of them.
bool is_tag_list(const std::string& arg) {
  return !arg.empty() && arg.find_first_not_of("0123456789, ") == std::string::npos &&
         arg.find_first_of("0123456789") != std::string::npos;
}

/// The tags of a --pin-tags argument with where each came from: a list, else a file of one tag
/// per line (`#` comments). Read before the mesh, so a missing file costs no read.
struct TagLines {
  std::string source;  ///< "--pin-tags" or the file name, for messages
  bool from_file = false;
  ListLines lines;
};

TagLines read_pin_tags(const std::string& arg) {
  TagLines t;
  if (!is_tag_list(arg)) {
    t.source = arg;
    t.from_file = true;
    t.lines = read_list_lines(arg, "pin-tag file");
    return t;
  }
  t.source = "--pin-tags";
  std::string tag;
  for (size_t i = 0; i <= arg.size(); ++i) {
    if (i < arg.size() && arg[i] != ',') {
      if (arg[i] != ' ') tag += arg[i];
      continue;
    }
    if (!tag.empty()) t.lines.emplace_back(0, tag);
    tag.clear();
  }
  return t;
}

/// The node indices of the Gmsh node tags in `tags` (Mesh::node_tags: an MSH file's own ids,
/// not file order). Errors name the file and line (or the flag) and the tag.
std::vector<uint32_t> pin_tag_ids(const TagLines& tags, const Mesh& mesh,
                                  const std::string& format) {
  if (tags.lines.empty()) return {};
  if (format != "msh" || mesh.node_tags.size() != mesh.num_nodes())
    throw MeshError("--pin-tags: the input (" + format +
                    ") has no node tags; only Gmsh MSH files do (--pins and --pin-file take "
                    "0-based node ids)");
  std::vector<std::pair<int64_t, uint32_t>> by_tag(mesh.num_nodes());
  for (size_t i = 0; i < by_tag.size(); ++i) by_tag[i] = {mesh.node_tags[i], uint32_t(i)};
  std::sort(by_tag.begin(), by_tag.end());
  std::vector<uint32_t> ids;
  for (const auto& [lineno, text] : tags.lines) {
    const long long line = tags.from_file ? lineno : 0;
    if (text.find_first_not_of("0123456789") != std::string::npos || text.size() > 18)
      throw file_error(
          tags.source, line,
          "not a node tag (a positive integer, one per line): " + quoted_excerpt(text));
    const int64_t tag = std::stoll(text);
    auto it = std::lower_bound(by_tag.begin(), by_tag.end(), std::make_pair(tag, uint32_t(0)));
    if (it == by_tag.end() || it->first != tag)
      throw file_error(tags.source, line,
                       "node tag " + text + " is not in the mesh (its tags run from " +
                           std::to_string(by_tag.front().first) + " to " +
                           std::to_string(by_tag.back().first) + ")");
    ids.push_back(it->second);
  }
  return ids;
}

/// True when a and b are consecutive corners of an element of `mesh` (topology built).
bool is_mesh_edge(const Mesh& mesh, uint32_t a, uint32_t b) {
  for (uint32_t j = mesh.node_elem_offsets[a]; j < mesh.node_elem_offsets[a + 1]; ++j) {
    const uint32_t e = mesh.node_elems[j];
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int i = 0; i < n; ++i)
      if ((v[i] == a && v[(i + 1) % n] == b) || (v[i] == b && v[(i + 1) % n] == a)) return true;
  }
  return false;
}

/// Feature edges from the lines of a file: two 0-based node ids per line (an edge of the mesh).
/// Returned flattened, as SurfaceOptions::feature_edges.
std::vector<uint32_t> feature_edge_ids(const std::string& path, const ListLines& lines,
                                       const Mesh& mesh) {
  std::vector<uint32_t> ids;
  for (const auto& [lineno, text] : lines) {
    std::istringstream in(text);
    std::string tok[3];
    int count = 0;
    while (count < 3 && in >> tok[count]) ++count;
    if (count != 2) throw file_error(path, lineno, "expected two node ids (0-based) per line");
    const uint32_t a = parse_node_id(path, lineno, tok[0], mesh.num_nodes(), "0-based");
    const uint32_t b = parse_node_id(path, lineno, tok[1], mesh.num_nodes(), "0-based");
    if (!is_mesh_edge(mesh, a, b))
      throw file_error(path, lineno,
                       "nodes " + tok[0] + " and " + tok[1] + " are not joined by an edge");
    ids.insert(ids.end(), {a, b});
  }
  return ids;
}

/// Which path the mesh took: "planar (plane normal NX NY NZ)" or "surface".
std::string path_label(const Mesh& mesh) {
  if (mesh.dim == 3) return "surface";
  const Vec3 n = plane_normal(mesh);
  char text[96];
  // + 0.0 prints -0 as 0.
  std::snprintf(text, sizeof text, "planar (plane normal %.6g %.6g %.6g)", n.x + 0.0, n.y + 0.0,
                n.z + 0.0);
  return text;
}

/// The summary line on stderr: before -> after, cycles, time, untangling, where the cycles ran,
/// the path taken.
void print_summary(const SmoothOptions& o, const QualitySummary& before,
                   const QualitySummary& after, const RunReport& rep, const Smoother& smoother,
                   const Mesh& result) {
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
  const std::string variant =
      o.method == SmoothMethod::Sso ? std::string(", ") + variant_name(o.sso.variant) : "";
  std::fprintf(stderr,
               "meshsmooth: smooth (%s%s): mean %.4f -> %.4f, min %.4f -> %.4f, invalid %zu -> "
               "%zu, %zu cycles%s, %.2f s%s, %s\n",
               method_name(o.method), variant.c_str(), before.mean, after.mean, before.min,
               after.min, rep.initial_invalid, rep.invalid_after, rep.cycles.size(), where.c_str(),
               rep.seconds, tangle.c_str(), path_label(result).c_str());
  const ToleranceReport& t = rep.tolerance;
  if (t.ran && t.elements_over > 0)
    std::fprintf(stderr,
                 "meshsmooth: tolerance %.4g mean edge lengths: %zu elements were over it after "
                 "the passes; %zu node moves pulled back in %d rounds\n",
                 o.surface.max_deviation, t.elements_over, t.nodes_pulled_back, t.rounds);
  if (t.elements_left > 0)
    std::fprintf(stderr,
                 "meshsmooth: warning: %zu elements stay over the tolerance: their nodes are "
                 "pinned away from where they were loaded\n",
                 t.elements_left);
}

/// The report as JSON, to stdout for "-" (a failed write is an error), else to the file.
void write_report(const std::string& path, const nlohmann::json& json) {
  if (path == "-") {
    std::cout << json.dump(2) << "\n";
    std::cout.flush();
    if (!std::cout) throw MeshError("--report -: cannot write to stdout");
    return;
  }
  write_file_atomically(path, [&](std::ostream& out) { out << json.dump(2) << "\n"; });
}

/// The smooth command's stages on the progress line (StageProgress), in order.
enum SmoothStage : size_t { kReading, kCycles, kFinish, kPolish, kWriting };

/// The progress line of a smooth run: on a terminal once the run has taken a second (default),
/// on stderr at every stage and cycle (--progress, so it can be tested), or never.
std::unique_ptr<StageProgress> smooth_progress(const SmoothArgs& a) {
  std::vector<std::string> stages{"reading " + a.in, "smoothing", "finish pass", "polish",
                                  "writing " + a.out};
  if (a.progress)
    return std::make_unique<StageProgress>("smooth", std::move(stages), ProgressOptions{0.0, 0.0},
                                           std::cerr, true);
  if (a.no_progress)
    return std::make_unique<StageProgress>("smooth", std::move(stages), ProgressOptions{},
                                           std::cerr, false);
  return std::make_unique<StageProgress>("smooth", std::move(stages));
}

void run_smooth(const SmoothArgs& a, const OptionFlags& flags, const OutputFlags& output) {
  // Everything that does not need the mesh is checked before it is read: a typo in an output
  // name or an option must not cost a whole read and smoothing run.
  SmoothOptions o;
  o.keep_history = false;
  flags.apply(o);
  if (const std::string error = validate(o); !error.empty()) throw MeshError(error);
  check_output_path(a.out);
  output.check(a.out);
  if (!a.report.empty() && a.report != "-") check_writable_target(a.report);
  // More threads than this only oversubscribe the cores, and OpenMP crashes or runs out of memory
  // making millions of them.
  const int max_threads = 4 * int(std::max(1u, std::thread::hardware_concurrency()));
  if (a.threads < 0 || a.threads > max_threads)
    throw MeshError("--threads: " + std::to_string(a.threads) + " is outside [0, " +
                    std::to_string(max_threads) + "] (0: all; at most 4 x the " +
                    std::to_string(max_threads / 4) + " hardware threads)");
  const ListLines pin_lines =
      a.pin_file.empty() ? ListLines{} : read_list_lines(a.pin_file, "pin file");
  const TagLines pin_tags = a.pin_tags.empty() ? TagLines{} : read_pin_tags(a.pin_tags);
  if (!a.slide_groups.empty() && o.method != SmoothMethod::Sso)
    throw MeshError(std::string("--slide-group: only the sso method slides nodes along a curve (") +
                    method_name(o.method) + " would move them off it)");
  const ListLines feature_lines = a.feature_edges_file.empty()
                                      ? ListLines{}
                                      : read_list_lines(a.feature_edges_file, "feature-edge file");
#ifdef _OPENMP
  if (a.threads > 0) omp_set_num_threads(a.threads);
#endif

  std::unique_ptr<StageProgress> progress = smooth_progress(a);
  progress->begin(kReading);
  ReadReport read;
  Mesh mesh;
  try {
    mesh = load_mesh_verbose(a.in, &read);
  } catch (const VolumeMeshError&) {
    const nlohmann::json volume_report =
        volume_smooth(a.in, a.out, o, a.threads, output.volume_msh_version());
    if (!a.report.empty()) write_report(a.report, volume_report);
    return;
  }
  // The file's normals stay right only where nodes did not move (core/io/node_attributes.h).
  const std::vector<Vec3> loaded_points =
      mesh.node_normals.empty() ? std::vector<Vec3>{} : mesh.points;
  for (uint32_t id : o.boundary.pins)  // --pins (a pin file's ids are checked as it is read)
    if (id >= mesh.num_nodes())
      throw MeshError("--pins: node " + std::to_string(id) + " out of range (mesh has " +
                      std::to_string(mesh.num_nodes()) + " nodes)");
  for (uint32_t id : pin_file_ids(a.pin_file, pin_lines, mesh.num_nodes()))
    o.boundary.pins.push_back(id);
  for (const std::string& group : a.pin_groups)
    for (uint32_t id : physical_group_nodes(mesh, group)) o.boundary.pins.push_back(id);
  for (uint32_t id : pin_tag_ids(pin_tags, mesh, read.format)) o.boundary.pins.push_back(id);
  // A surface's nodes slide along feature lines: the curve becomes one.
  for (const std::string& group : a.slide_groups)
    for (uint32_t id : physical_group_edges(mesh, group))
      (mesh.dim == 3 ? o.surface.feature_edges : o.boundary.slide_edges).push_back(id);
  if (!a.feature_edges_file.empty())
    o.surface.feature_edges = feature_edge_ids(a.feature_edges_file, feature_lines, mesh);
  const Metric metric = o.metric;
  const QualityStats before = compute_quality_stats(mesh, metric);
  SmoothReport report;
  report.before = stats_to_json(before, mesh, metric);
  report.before_both = both_metrics_json(mesh);

  // Large planar meshes are smoothed renumbered, and come back in the file's numbering
  // (core/smoother/user_order.h). Device cuda: throws "no CUDA device: ..." here (one line,
  // exit 2) when there is none.
  UserOrderSmoother engine(std::move(mesh), o, reorder_mode(a.reorder, "--reorder"));
  Smoother& smoother = engine.smoother();
  const SmoothOptions eff = effective_options(o);
  progress->begin(kCycles);
  char detail[128];
  const ProgressCallback on_cycle = [&](const CycleReport& c) {
    std::snprintf(detail, sizeof detail, "cycle %d of %d, mean %.4f min %.4f invalid %zu", c.cycle,
                  eff.stop.cycles, c.mean_quality, c.min_quality, c.invalid);
    progress->detail(detail);
  };
  const PassCallback on_pass = [&](const PassProgress& p) {
    std::string text = "round " + std::to_string(p.round);
    if (p.sweep > 0) text += ", sweep " + std::to_string(p.sweep);
    progress->begin(std::string(p.pass) == "polish" ? kPolish : kFinish, text);
  };
  RunReport rep = smoother.run(on_cycle, nullptr, on_pass);
  progress->begin(kWriting);

  WriteOptions wo;
  output.apply(read, wo);
  wo.element_quality = engine.qualities();
  if (!a.report.empty()) report.worst = engine.explain_worst(5);
  Mesh with_normals;  // only for a file with normals, whose moved nodes get new ones
  if (!loaded_points.empty()) {
    with_normals = engine.take_user_mesh();
    refresh_moved_normals(with_normals, loaded_points);
  }
  const Mesh& result = loaded_points.empty() ? engine.user_mesh() : with_normals;
  write_mesh(result, a.out, wo);

  const QualityStats after = compute_quality_stats(result, metric);
  if (!a.report.empty()) {
    report.input = a.in;
    report.output = a.out;
    report.effective = eff;
    report.after = stats_to_json(after, result, metric);
    report.after_both = both_metrics_json(result);
    report.run = &rep;
    report.device_kind = cycle_device_name(o.device);
    if (o.device != CycleDevice::Cpu) report.device = &smoother.device_status();
    report.reordered = engine.reordered();
    report.planar = result.dim == 2;
    report.plane_normal = plane_normal(result);
    write_report(a.report, smooth_report_json(report));
  }

  progress.reset();  // the progress line ends before the summary line
  print_summary(o, before.total, after.total, rep, smoother, result);
}

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "smooth", "Smooth a planar mesh (SSO by default) or a surface mesh (SSO-QEM)");
  auto a = std::make_shared<SmoothArgs>();
  cmd->add_option("IN", a->in, "input mesh")->required();
  cmd->add_option("-o,--output", a->out, "output mesh")->required();
  auto flags = std::make_shared<OptionFlags>(cmd);
  cmd->add_option("--pin-file", a->pin_file,
                  "file of 0-based node ids to keep fixed, one per line (added to --pins)");
  cmd->add_option("--pin-group", a->pin_groups,
                  "MSH: keep every node of this physical group fixed (its name or tag; "
                  "repeatable)")
      ->allow_extra_args(false);  // one group per flag: never the input name after it
  cmd->add_option("--pin-tags", a->pin_tags,
                  "MSH: keep these Gmsh node tags fixed: a list (7,12,40) or a file of one tag "
                  "per line (the file's own ids, not 0-based order)");
  cmd->add_option("--slide-group", a->slide_groups,
                  "MSH: the nodes of this physical curve (name or tag) slide along it, its ends "
                  "and corners fixed, as --boundary slide does for the boundary (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--feature-edges", a->feature_edges_file,
                  "surfaces: file of feature edges kept as lines, two 0-based node ids per line");
  cmd->add_option("--report", a->report, "write a JSON report here (- for stdout)");
  cmd->add_option("--threads", a->threads, "OpenMP threads (default: all; results identical)");
  cmd->add_option("--reorder", a->reorder,
                  "auto | on | off: smooth in a space-filling-curve numbering, output in the "
                  "file's (auto: from 100000 elements)")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  auto* progress = cmd->add_flag("--progress", a->progress,
                                 "print the progress line on stderr at every stage, terminal or "
                                 "not (default: on a terminal, once a run takes over a second)");
  cmd->add_flag("--no-progress", a->no_progress, "never print the progress line")
      ->excludes(progress);
  auto output = std::make_shared<OutputFlags>(cmd);
  cmd->callback([a, flags, output] { run_smooth(*a, *flags, *output); });
}

RegisterCommand reg(setup);

}  // namespace
}  // namespace meshsmooth::cli
