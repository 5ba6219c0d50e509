#include "app/studio/commands.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "app/cli/json_report.h"
#include "app/studio/inspector.h"
#include "app/studio/picking.h"
#include "core/io/atomic_file.h"
#include "core/io/io.h"
#include "core/io/node_attributes.h"
#include "core/mesh/error.h"
#include "core/quality/stats.h"
#include "core/smoother/option_table.h"

namespace meshsmooth::studio {

namespace {

CommandResult fail(Document& doc, std::string message) {
  doc.log(LogLine::Level::Error, message);
  return {false, std::move(message), {}};
}

CommandResult busy(Document& doc) {
  return fail(doc, "busy: " + doc.job_label() + " (Cancel first)");
}

CommandResult done(Document& doc, std::string message) {
  doc.log(LogLine::Level::Info, message);
  return {true, std::move(message), {}};
}

bool valid_node(const Document& doc, long n) {
  return n >= 0 && size_t(n) < doc.mesh().num_nodes();
}

// Reads and loads on this thread (scripts, tests); the window reads on a worker instead.
CommandResult read_and_load(Document& doc, const std::string& path) {
  ReadReport report;
  Mesh mesh;
  const auto start = std::chrono::steady_clock::now();
  try {
    mesh = read_mesh(path, &report);
  } catch (const MeshError& e) {
    return fail(doc, std::string("cannot open: ") + e.what() +
                         (doc.has_mesh() ? " (the previous mesh stays)" : ""));
  }
  for (const std::string& m : report.messages) doc.log(LogLine::Level::Warning, m);
  const size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
  doc.load(std::move(mesh), path);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char took[48];
  std::snprintf(took, sizeof took, " (%.2f s)", seconds);
  return done(doc, "opened " + path + ": " + std::to_string(nn) + " nodes, " + std::to_string(ne) +
                       " elements" + took);
}

CommandResult export_mesh(Document& doc, const Command& cmd) {
  const std::string& path = cmd.text;
  WriteOptions options;
  options.element_quality = doc.quality();
  const std::string pins = pins_path_for(path);
  try {
    if (doc.mesh().node_normals.empty()) {
      write_mesh(doc.mesh(), path, options);
    } else {  // the file's normals are stale where nodes moved (core/io/node_attributes.h)
      Mesh with_normals = doc.mesh();
      refresh_moved_normals(with_normals, doc.original_points());
      write_mesh(with_normals, path, options);
    }
    write_pins(doc.mesh(), pins);
  } catch (const MeshError& e) {
    return fail(doc, std::string("cannot export: ") + e.what());
  }
  doc.mark_saved();
  return done(doc, "exported " + path + " (pins in " + pins + ")");
}

CommandResult no_message() {
  return {true, "", {}};
}

CommandResult open_mesh(Document& doc, const Command& cmd) {
  if (doc.background_jobs) {
    doc.start_open_job(cmd.text);
    return no_message();
  }
  return read_and_load(doc, cmd.text);
}

CommandResult screenshot(Document& doc, const Command& cmd) {
  doc.pending_screenshot = cmd.text;
  return no_message();
}

CommandResult quit(Document& doc, const Command&) {
  doc.quit_requested = true;
  return {true, "quit", {}};
}

// --- view ---

CommandResult set_colormap(Document& doc, const Command& cmd) {
  auto id = render::parse_colormap(cmd.text);
  if (!id)
    return fail(doc, "unknown colour map '" + cmd.text + "' (viridis, turbo, coolwarm, grayscale)");
  doc.view.colormap = *id;
  return no_message();
}

CommandResult set_reversed(Document& doc, const Command& cmd) {
  doc.view.reversed = cmd.n != 0;
  return no_message();
}

CommandResult set_histogram_range(Document& doc, const Command& cmd) {
  if (cmd.text != "data" && cmd.text != "unit")
    return fail(doc, "histogram-range: expected data or unit, got '" + cmd.text + "'");
  doc.view.histogram_fit_to_data = cmd.text == "data";
  return no_message();
}

CommandResult set_histogram_log(Document& doc, const Command& cmd) {
  doc.view.histogram_log = cmd.n != 0;
  return no_message();
}

CommandResult set_range(Document& doc, const Command& cmd) {
  if (cmd.text == "auto") {
    doc.view.range.mode = render::ColorRange::Mode::Auto;
    if (doc.has_mesh()) doc.refresh_auto_range();
  } else if (cmd.text == "unit") {
    doc.view.range.mode = render::ColorRange::Mode::Unit;
  } else if (cmd.text == "fixed") {
    if (!(cmd.a < cmd.b)) return fail(doc, "colour range needs lo < hi");
    doc.view.range = {render::ColorRange::Mode::Fixed, cmd.a, cmd.b};
  } else {
    return fail(doc, "colour range is auto, unit or two numbers");
  }
  return no_message();
}

CommandResult show_panels(Document& doc, const Command& cmd) {
  doc.view.show_panels = cmd.n != 0;
  return no_message();
}

// n < 0 toggles (the keys), else on/off.
CommandResult show_edges(Document& doc, const Command& cmd) {
  doc.view.show_edges = cmd.n < 0 ? !doc.view.show_edges : cmd.n != 0;
  return no_message();
}

CommandResult show_ghost(Document& doc, const Command& cmd) {
  doc.view.ghost = cmd.n < 0 ? !doc.view.ghost : cmd.n != 0;
  return no_message();
}

CommandResult show_features(Document& doc, const Command& cmd) {
  doc.view.show_features = cmd.n < 0 ? !doc.view.show_features : cmd.n != 0;
  return no_message();
}

CommandResult split_view(Document& doc, const Command& cmd) {
  doc.view.split = cmd.n != 0;
  doc.view.fit_requested = true;
  return no_message();
}

CommandResult show_nodes(Document& doc, const Command& cmd) {
  if (cmd.text == "none")
    doc.view.nodes = NodeDisplay::None;
  else if (cmd.text == "marked")
    doc.view.nodes = NodeDisplay::Marked;
  else if (cmd.text == "all")
    doc.view.nodes = NodeDisplay::All;
  else
    return fail(doc, "nodes: none, marked or all");
  return no_message();
}

CommandResult set_progressive(Document& doc, const Command& cmd) {
  if (cmd.n < -1) return fail(doc, "progressive is on, off or a number of chunks >= 1");
  doc.view.progressive_chunks = cmd.n;
  return no_message();
}

CommandResult fit(Document& doc, const Command&) {
  doc.view.fit_requested = true;
  return no_message();
}

// --- pins and selection (pin edits are undoable steps) ---

// on: pin; off: unpin; toggle: the opposite of the node's state.
enum class PinChange { On, Off, Toggle };

CommandResult pin_node(Document& doc, long n, PinChange change) {
  const Mesh& mesh = doc.mesh();
  if (!valid_node(doc, n))
    return fail(doc, "no node " + std::to_string(n) + " (the mesh has " +
                         std::to_string(mesh.num_nodes()) + " nodes, numbered from 0)");
  const bool on =
      change == PinChange::On || (change == PinChange::Toggle && !mesh.pinned[size_t(n)]);
  doc.push_undo((on ? "pin " : "unpin ") + std::to_string(n));
  doc.set_pinned(size_t(n), on);
  return done(doc, (on ? "pinned node " : "unpinned node ") + std::to_string(n));
}

CommandResult pin(Document& doc, const Command& cmd) {
  return pin_node(doc, cmd.n, PinChange::On);
}

CommandResult unpin(Document& doc, const Command& cmd) {
  return pin_node(doc, cmd.n, PinChange::Off);
}

CommandResult toggle_pin(Document& doc, const Command& cmd) {
  return pin_node(doc, cmd.n, PinChange::Toggle);
}

CommandResult pin_boundary(Document& doc, const Command&) {
  doc.push_undo("pin boundary");
  doc.pin_boundary();
  return done(doc, "pinned all boundary nodes");
}

CommandResult unpin_all(Document& doc, const Command&) {
  doc.push_undo("unpin all");
  doc.unpin_all();
  return done(doc, "unpinned all nodes");
}

CommandResult pin_selected(Document& doc, bool on) {
  doc.push_undo(on ? "pin selection" : "unpin selection");
  for (size_t i = 0; i < doc.mesh().num_nodes(); ++i)
    if (doc.selected()[i]) doc.set_pinned(i, on);
  return done(doc, std::string(on ? "pinned " : "unpinned ") + std::to_string(doc.num_selected()) +
                       " selected nodes");
}

CommandResult pin_selection(Document& doc, const Command&) {
  return pin_selected(doc, true);
}

CommandResult unpin_selection(Document& doc, const Command&) {
  return pin_selected(doc, false);
}

CommandResult load_pins(Document& doc, const Command& cmd) {
  std::vector<size_t> ids;
  try {
    ids = read_pins(cmd.text, doc.mesh().num_nodes());
  } catch (const MeshError& e) {
    return fail(doc, std::string("cannot load pins: ") + e.what());
  }
  doc.push_undo("load pins");
  doc.unpin_all();
  for (size_t i : ids) doc.set_pinned(i, true);
  return done(doc, "loaded " + std::to_string(ids.size()) + " pins from " + cmd.text);
}

// n: 0 replaces the selection, 1 adds to it, 2 removes from it.
CommandResult select_box(Document& doc, const Command& cmd) {
  const Mesh& mesh = doc.mesh();
  const double x0 = std::min(cmd.a, cmd.c), x1 = std::max(cmd.a, cmd.c);
  const double y0 = std::min(cmd.b, cmd.d), y1 = std::max(cmd.b, cmd.d);
  if (cmd.n == 0) doc.clear_selection();
  if (mesh.dim == 3) {
    // Half a mean edge of depth slack: a node on the surface it sits on is never hidden by
    // its own faces, one on the far side of a body (many edges behind) always is.
    for (size_t i : visible_nodes_in_box(mesh, doc.view.camera3d, doc.view.viewport3d, {x0, y0},
                                         {x1, y1}, 0.5 * doc.mean_edge()))
      doc.set_selected(i, cmd.n != 2);
  } else {
    for (size_t i = 0; i < mesh.num_nodes(); ++i) {
      const Vec3& p = mesh.points[i];
      if (p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1) doc.set_selected(i, cmd.n != 2);
    }
  }
  return {true, std::to_string(doc.num_selected()) + " nodes selected", {}};
}

CommandResult select_range(Document& doc, const Command& cmd) {
  if (!(cmd.a <= cmd.b)) return fail(doc, "select-range needs A <= B");
  const Mesh& mesh = doc.mesh();
  doc.view.highlight = std::array<double, 2>{cmd.a, cmd.b};
  doc.clear_selection();
  size_t count = 0;
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const double q = doc.quality()[e];
    if (q < cmd.a || q > cmd.b) continue;
    ++count;
    const uint32_t* v = mesh.element(e);
    for (int k = 0; k < mesh.element_size(e); ++k) doc.set_selected(v[k], true);
  }
  return done(doc, std::to_string(count) + " elements with quality in [" + std::to_string(cmd.a) +
                       ", " + std::to_string(cmd.b) + "], " + std::to_string(doc.num_selected()) +
                       " nodes selected");
}

CommandResult clear_selection(Document& doc, const Command&) {
  doc.clear_selection();
  doc.view.highlight.reset();
  return no_message();
}

// n < 0 closes the inspector. The element's explanation (what limits it) goes to the log.
CommandResult inspect(Document& doc, const Command& cmd) {
  if (cmd.n < 0) {
    doc.view.inspected.reset();
    return no_message();
  }
  if (size_t(cmd.n) >= doc.mesh().num_elements())
    return fail(doc, "no element " + std::to_string(cmd.n) + " (the mesh has " +
                         std::to_string(doc.mesh().num_elements()) + ", numbered from 0)");
  doc.view.inspected = size_t(cmd.n);
  const std::string& why = doc.update_inspection();
  return why.empty() ? no_message() : done(doc, why);
}

// The list of worst elements' click: the view flies to the element (on a surface, looking at
// it along its loaded normal), the inspector opens on it, and the nodes that smoothing may move
// are selected (drawn in the selection colour, ready to pin).
CommandResult focus(Document& doc, const Command& cmd) {
  const Mesh& mesh = doc.mesh();
  if (cmd.n < 0 || size_t(cmd.n) >= mesh.num_elements())
    return fail(doc, "no element " + std::to_string(cmd.n) + " (the mesh has " +
                         std::to_string(mesh.num_elements()) + ", numbered from 0)");
  const size_t e = size_t(cmd.n);
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  Vec3 c{};
  for (int k = 0; k < n; ++k) c += mesh.points[v[k]];
  c = (1.0 / n) * c;
  double r = 0;
  for (int k = 0; k < n; ++k) r = std::max(r, norm(mesh.points[v[k]] - c));
  const double around = r > 0 ? 6 * r : 1.0;  // the element fills about a sixth of the view
  if (mesh.dim == 3) {
    Camera3D& cam = doc.view.camera3d;
    const Vec3 normal = e < mesh.ref_normals.size() ? mesh.ref_normals[e] : Vec3{0, 0, 1};
    cam.yaw = std::atan2(normal.x, normal.z);  // eye() - center along the normal
    cam.pitch = std::clamp(std::asin(std::clamp(normal.y, -1.0, 1.0)), -Camera3D::kMaxPitch,
                           Camera3D::kMaxPitch);
    cam.fit(c, around, doc.view.viewport3d);
    cam.scene_radius = bounding_sphere(mesh).second;  // near and far planes hold the whole mesh
  } else {
    doc.view.camera.fit(Vec2{c.x - around, c.y - around}, Vec2{c.x + around, c.y + around},
                        doc.view.viewport3d);
  }
  doc.view.fit_requested = false;
  doc.view.inspected = e;
  doc.update_inspection();
  doc.clear_selection();
  const std::optional<WorstElement> w = doc.explain_element(e);
  size_t movable = 0;
  for (int k = 0; k < n; ++k) {
    const bool moves = w ? can_move(w->freedom[size_t(k)]) : !mesh.pinned[v[k]];
    if (moves) doc.set_selected(v[k], true);
    movable += moves;
  }
  return done(doc, "element " + std::to_string(e) + ": " + std::to_string(movable) + " of its " +
                       std::to_string(n) + " nodes can move (selected)");
}

// --- print: one JSON line for scripts and tests ---

std::vector<size_t> flagged_nodes(const std::vector<uint8_t>& flags) {
  std::vector<size_t> ids;
  for (size_t i = 0; i < flags.size(); ++i)
    if (flags[i]) ids.push_back(i);
  return ids;
}

CommandResult print(Document& doc, const Command& cmd) {
  nlohmann::json j;
  if (cmd.text == "stats") {
    // What the statistics panel shows, in the schema and with the defaults of `stats --json`.
    j = cli::stats_to_json(quality_stats(doc.mesh(), doc.quality()), doc.mesh(), doc.metric());
  } else if (cmd.text == "inspector") {
    if (!doc.view.inspected)
      return fail(doc, "print inspector: no element is inspected (inspect ELEMENT first)");
    return {true, "", inspected_json(doc, inspect_element(doc, *doc.view.inspected))};
  } else if (cmd.text == "selection") {
    const std::vector<size_t> ids = flagged_nodes(doc.selected());
    j = {{"selected", ids}, {"count", ids.size()}, {"range", nullptr}};
    if (const auto& hl = doc.view.highlight) j["range"] = {(*hl)[0], (*hl)[1]};
  } else if (cmd.text == "pins") {
    const std::vector<size_t> ids = flagged_nodes(doc.mesh().pinned);
    j = {{"pinned", ids}, {"count", ids.size()}};
  } else if (cmd.text == "compare") {
    // Each method's statistics in the schema of `stats --json` of its result, so that a test
    // can hold them against `meshsmooth smooth --method X` then `meshsmooth stats --json`.
    if (doc.comparison().empty()) return fail(doc, "print compare: no comparison (compare first)");
    j = {{"from_cycle", doc.comparison_cycle()}, {"methods", nlohmann::json::array()}};
    for (const MethodOutcome& o : doc.comparison()) {
      nlohmann::json m = {{"method", method_name(o.method)}};
      if (o.error.empty()) {
        Mesh result = doc.mesh();
        result.points = o.points;
        m["stats"] = cli::stats_to_json(o.stats, result, doc.metric());
        m["cycles"] = o.cycles.size();
      } else {
        m["error"] = o.error;
      }
      j["methods"].push_back(m);
    }
  } else {
    return fail(doc, "print: expected stats, inspector, selection, pins or compare, got '" +
                         cmd.text + "'");
  }
  return {true, "", j.dump()};
}

// --- history ---

CommandResult undo(Document& doc, const Command&) {
  if (!doc.undo()) return fail(doc, "nothing to undo");
  return done(doc, "undo (cycle " + std::to_string(doc.cycle()) + ")");
}

CommandResult redo(Document& doc, const Command&) {
  if (!doc.redo()) return fail(doc, "nothing to redo");
  return done(doc, "redo (cycle " + std::to_string(doc.cycle()) + ")");
}

CommandResult jump_to_cycle(Document& doc, const Command& cmd) {
  if (!doc.jump_to_cycle(cmd.n))
    return fail(doc, "cycle " + std::to_string(cmd.n) + " is not in the history");
  return done(doc, "at cycle " + std::to_string(doc.cycle()));
}

// --- smoothing options (live: they apply from the next cycle) ---

CommandResult set_smoothing_option(Document& doc, const Command& cmd) {
  // The metric re-measures the document's quality, which a running job measures too: it waits
  // for the job.
  if (cmd.text == "metric" && doc.busy()) return busy(doc);
  const std::string error = doc.set_option(cmd.text, cmd.value);
  if (!error.empty()) return fail(doc, error);
  return done(doc, cmd.text + " " + option_value(doc.smooth_options(), cmd.text));
}

// --- cycles ---

CommandResult step(Document& doc, const Command& cmd) {
  if (cmd.n < 1 || cmd.n > kMaxCycles)
    return fail(doc, "step wants a number of cycles in [1, " + std::to_string(kMaxCycles) + "]");
  std::vector<CycleReport> reports;
  try {
    if (doc.background_jobs) {
      doc.start_step_job(int(cmd.n));
      return no_message();
    }
    reports = doc.step(int(cmd.n));
  } catch (const MeshError& e) {
    doc.playing = false;
    return fail(doc, std::string("cannot smooth: ") + e.what());
  }
  const CycleReport& r = reports.back();
  double seconds = 0;
  for (const CycleReport& c : reports) seconds += c.seconds;
  // The guard's pull-backs named as what they are: nodes moved back towards where they were
  // because their move would have inverted an element (a bare "N reset" explained nothing).
  char line[240];
  std::snprintf(line, sizeof line,
                "cycle %ld: mean %.4f, min %.4f, %zu invalid; the validity guard pulled back %zu "
                "nodes whose move would invert an element; %.1f ms per cycle",
                doc.cycle(), r.mean_quality, r.min_quality, r.invalid, r.nodes_reset,
                1000 * seconds / double(reports.size()));
  return done(doc, line);
}

// The worst-element pass or the whole default run: in the window a background job, in a
// script now.
template <class Report>
CommandResult engine_pass(Document& doc, void (Document::*start_job)(), Report (Document::*now)()) {
  if (doc.background_jobs) {
    (doc.*start_job)();
    return no_message();
  }
  Report r;
  try {
    r = (doc.*now)();
  } catch (const MeshError& e) {
    return fail(doc, std::string("cannot smooth: ") + e.what());
  }
  return done(doc, describe(r));
}

CommandResult finish(Document& doc, const Command&) {
  return engine_pass(doc, &Document::start_finish_job, &Document::finish);
}

CommandResult run(Document& doc, const Command&) {
  return engine_pass(doc, &Document::start_run_job, &Document::run);
}

CommandResult compare(Document& doc, const Command&) {
  if (doc.background_jobs) {
    doc.start_compare_job();
    return no_message();
  }
  doc.compare();
  return done(doc, describe(doc.comparison(), doc.comparison_cycle()));
}

CommandResult keep(Document& doc, const Command& cmd) {
  SmoothMethod m;
  if (!parse_method(cmd.text, &m))
    return fail(doc, "keep: expected sso, getme, smart-laplace or laplace, got '" + cmd.text + "'");
  if (!doc.keep_method(m))
    return fail(doc, "keep " + cmd.text + ": the comparison has no result for it (compare first)");
  return done(doc, "kept the " + cmd.text + " result (cycle " + std::to_string(doc.cycle()) + ")");
}

CommandResult play(Document& doc, const Command&) {
  doc.playing = true;
  return no_message();
}

CommandResult pause(Document& doc, const Command&) {
  doc.playing = false;
  return no_message();
}

CommandResult toggle_play(Document& doc, const Command&) {
  doc.playing = !doc.playing;
  return no_message();
}

CommandResult reset(Document& doc, const Command&) {
  doc.playing = false;
  doc.reset_to_original();
  return done(doc, "reset to the original positions");
}

CommandResult cancel(Document& doc, const Command&) {
  doc.cancel_job();
  return no_message();
}

using K = CommandKind;
using A = ScriptArgs;
constexpr bool kMesh = true, kNoMesh = false;   // needs_mesh
constexpr bool kIdle = true, kAnyTime = false;  // refused_while_busy

const std::vector<CommandInfo> kCommands = {
    // {kind, script word, arguments, script args, needs_mesh, refused_while_busy, handler}
    {K::Open, "open", "PATH", A::Path, kNoMesh, kIdle, open_mesh},
    {K::Export, "export", "PATH", A::Path, kMesh, kAnyTime, export_mesh},
    {K::Screenshot, "screenshot", "PATH.png", A::Path, kMesh, kAnyTime, screenshot},
    {K::Quit, "quit", "", A::None, kNoMesh, kAnyTime, quit},
    {K::SetColormap, "colormap", "NAME", A::Word, kNoMesh, kAnyTime, set_colormap},
    {K::SetReversed, "reverse", "on|off", A::OnOff, kNoMesh, kAnyTime, set_reversed},
    {K::SetRange, "range", "auto|unit|LO HI", A::ColourRange, kNoMesh, kAnyTime, set_range},
    {K::HistogramRange, "histogram-range", "data|unit", A::Word, kNoMesh, kAnyTime,
     set_histogram_range},
    {K::HistogramLog, "histogram-log", "on|off", A::OnOff, kNoMesh, kAnyTime, set_histogram_log},
    {K::ShowPanels, "panels", "on|off", A::OnOff, kNoMesh, kAnyTime, show_panels},
    {K::ShowEdges, "edges", "on|off", A::OnOff, kNoMesh, kAnyTime, show_edges},
    {K::ShowGhost, "ghost", "on|off", A::OnOff, kNoMesh, kAnyTime, show_ghost},
    {K::ShowFeatures, "features", "on|off", A::OnOff, kNoMesh, kAnyTime, show_features},
    {K::SplitView, "split", "on|off", A::OnOff, kNoMesh, kAnyTime, split_view},
    {K::ShowNodes, "nodes", "none|marked|all", A::Word, kNoMesh, kAnyTime, show_nodes},
    {K::Fit, "fit", "", A::None, kNoMesh, kAnyTime, fit},
    {K::SetProgressive, "progressive", "on|off|CHUNKS", A::Chunks, kNoMesh, kAnyTime,
     set_progressive},
    {K::Pin, "pin", "ID", A::Integer, kMesh, kIdle, pin},
    {K::Unpin, "unpin", "ID", A::Integer, kMesh, kIdle, unpin},
    {K::TogglePin, nullptr, "", A::Integer, kMesh, kIdle, toggle_pin},
    {K::PinBoundary, "pin-boundary", "", A::None, kMesh, kIdle, pin_boundary},
    {K::UnpinAll, "unpin-all", "", A::None, kMesh, kIdle, unpin_all},
    {K::PinSelection, "pin-selection", "", A::None, kMesh, kIdle, pin_selection},
    {K::UnpinSelection, "unpin-selection", "", A::None, kMesh, kIdle, unpin_selection},
    {K::LoadPins, "load-pins", "PATH", A::Path, kMesh, kIdle, load_pins},
    {K::SelectBox, "select-box", "X0 Y0 X1 Y1", A::Box, kMesh, kAnyTime, select_box},
    {K::SelectRange, "select-range", "A B", A::Interval, kMesh, kAnyTime, select_range},
    {K::ClearSelection, "clear-selection", "", A::None, kMesh, kAnyTime, clear_selection},
    {K::Inspect, "inspect", "ELEMENT", A::Integer, kMesh, kAnyTime, inspect},
    {K::Focus, "focus", "ELEMENT", A::Integer, kMesh, kAnyTime, focus},
    {K::Print, "print", "stats|inspector|selection|pins|compare", A::Word, kMesh, kAnyTime, print},
    {K::SetOption, nullptr, "KEY VALUE", A::None, kMesh, kAnyTime, set_smoothing_option},
    {K::Step, "step", "[N]", A::Cycles, kMesh, kIdle, step},
    {K::Finish, "finish", "", A::None, kMesh, kIdle, finish},
    {K::Run, "run", "", A::None, kMesh, kIdle, run},
    {K::Compare, "compare", "", A::None, kMesh, kIdle, compare},
    {K::Keep, "keep", "METHOD", A::Word, kMesh, kIdle, keep},
    {K::Reset, "reset", "", A::None, kMesh, kIdle, reset},
    {K::JumpToCycle, "jump", "CYCLE", A::Integer, kMesh, kIdle, jump_to_cycle},
    {K::Undo, "undo", "", A::None, kMesh, kIdle, undo},
    {K::Redo, "redo", "", A::None, kMesh, kIdle, redo},
    {K::Play, nullptr, "", A::None, kMesh, kAnyTime, play},
    {K::Pause, nullptr, "", A::None, kMesh, kAnyTime, pause},
    {K::TogglePlay, nullptr, "", A::None, kMesh, kAnyTime, toggle_play},
    {K::Cancel, nullptr, "", A::None, kMesh, kAnyTime, cancel},
};

}  // namespace

std::string pins_path_for(const std::string& mesh_path) {
  size_t slash = mesh_path.find_last_of('/');
  size_t dot = mesh_path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return mesh_path + ".pins";
  return mesh_path.substr(0, dot) + ".pins";
}

std::vector<std::string> export_targets_present(const std::string& mesh_path) {
  std::vector<std::string> present;
  for (const std::string& p : {mesh_path, pins_path_for(mesh_path)}) {
    std::error_code ec;
    if (std::filesystem::exists(p, ec)) present.push_back(p);
  }
  return present;
}

void write_pins(const Mesh& mesh, const std::string& path) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# meshsmooth pins: 0-based node indices, one a line\n";
    for (size_t i = 0; i < mesh.num_nodes(); ++i)
      if (mesh.pinned[i]) out << i << '\n';
  });
}

std::vector<size_t> read_pins(const std::string& path, size_t num_nodes) {
  std::ifstream in(path);
  if (!in) throw file_error(path, 0, "cannot open file");
  std::vector<size_t> ids;
  std::string line;
  long long lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ss(line);
    long long id;
    if (!(ss >> id)) {
      std::string rest;
      if (std::istringstream(line) >> rest)
        throw file_error(path, lineno, "not a node id: " + rest);
      continue;
    }
    std::string extra;
    if (ss >> extra) throw file_error(path, lineno, "one node id per line expected");
    if (id < 0 || size_t(id) >= num_nodes)
      throw file_error(path, lineno,
                       "node " + std::to_string(id) + " out of range (0.." +
                           std::to_string(num_nodes - 1) + ")");
    ids.push_back(size_t(id));
  }
  return ids;
}

const std::vector<CommandInfo>& command_table() {
  return kCommands;
}

const CommandInfo* find_command(std::string_view word) {
  for (const CommandInfo& c : kCommands)
    if (c.word && word == c.word) return &c;
  return nullptr;
}

CommandResult apply(Document& doc, const Command& cmd) {
  const auto row = std::find_if(kCommands.begin(), kCommands.end(),
                                [&](const CommandInfo& c) { return c.kind == cmd.kind; });
  if (row == kCommands.end()) return fail(doc, "internal: a command without a row in the table");
  if (row->needs_mesh && !doc.has_mesh()) return fail(doc, "no mesh is open");
  if (row->refused_while_busy && doc.busy()) return busy(doc);
  CommandResult result = row->handler(doc, cmd);
  if (result.ok && doc.command_applied) doc.command_applied(cmd);
  return result;
}

}  // namespace meshsmooth::studio
