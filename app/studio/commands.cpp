#include "app/studio/commands.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/studio/picking.h"
#include "core/mesh/error.h"
#include "core/io/atomic_file.h"
#include "core/io/io.h"

namespace ms::studio {

namespace {

CommandResult fail(Document& doc, std::string message) {
  doc.log(LogLine::Level::Error, message);
  return {false, std::move(message)};
}

CommandResult done(Document& doc, std::string message) {
  doc.log(LogLine::Level::Info, message);
  return {true, std::move(message)};
}

bool valid_node(const Document& doc, long n) {
  return n >= 0 && size_t(n) < doc.mesh().num_nodes();
}

CommandResult open(Document& doc, const std::string& path) {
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

CommandResult export_mesh(Document& doc, const std::string& path) {
  WriteOptions options;
  options.element_quality = doc.quality();
  const std::string pins = pins_path_for(path);
  try {
    write_mesh(doc.mesh(), path, options);
    write_pins(doc.mesh(), pins);
  } catch (const MeshError& e) {
    return fail(doc, std::string("cannot export: ") + e.what());
  }
  doc.mark_saved();
  return done(doc, "exported " + path + " (pins in " + pins + ")");
}

// Pin edits are undoable steps.
CommandResult pin_edit(Document& doc, const Command& cmd) {
  const Mesh& mesh = doc.mesh();
  switch (cmd.kind) {
    case CommandKind::Pin:
    case CommandKind::Unpin:
    case CommandKind::TogglePin: {
      if (!valid_node(doc, cmd.n))
        return fail(doc, "no node " + std::to_string(cmd.n) + " (the mesh has " +
                             std::to_string(mesh.num_nodes()) + " nodes, numbered from 0)");
      bool on = cmd.kind == CommandKind::Pin ||
                (cmd.kind == CommandKind::TogglePin && !mesh.pinned[size_t(cmd.n)]);
      doc.push_undo((on ? "pin " : "unpin ") + std::to_string(cmd.n));
      doc.set_pinned(size_t(cmd.n), on);
      return done(doc, (on ? "pinned node " : "unpinned node ") + std::to_string(cmd.n));
    }
    case CommandKind::PinBoundary:
      doc.push_undo("pin boundary");
      doc.pin_boundary();
      return done(doc, "pinned all boundary nodes");
    case CommandKind::UnpinAll:
      doc.push_undo("unpin all");
      doc.unpin_all();
      return done(doc, "unpinned all nodes");
    case CommandKind::PinSelection:
    case CommandKind::UnpinSelection: {
      bool on = cmd.kind == CommandKind::PinSelection;
      doc.push_undo(on ? "pin selection" : "unpin selection");
      for (size_t i = 0; i < mesh.num_nodes(); ++i)
        if (doc.selected()[i]) doc.set_pinned(i, on);
      return done(doc, std::string(on ? "pinned " : "unpinned ") +
                           std::to_string(doc.num_selected()) + " selected nodes");
    }
    case CommandKind::LoadPins: {
      std::vector<size_t> ids;
      try {
        ids = read_pins(cmd.text, mesh.num_nodes());
      } catch (const MeshError& e) {
        return fail(doc, std::string("cannot load pins: ") + e.what());
      }
      doc.push_undo("load pins");
      doc.unpin_all();
      for (size_t i : ids) doc.set_pinned(i, true);
      return done(doc, "loaded " + std::to_string(ids.size()) + " pins from " + cmd.text);
    }
    default:
      break;
  }
  return fail(doc, "internal: not a pin command");
}

}  // namespace

std::string pins_path_for(const std::string& mesh_path) {
  size_t slash = mesh_path.find_last_of('/');
  size_t dot = mesh_path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return mesh_path + ".pins";
  return mesh_path.substr(0, dot) + ".pins";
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

CommandResult apply(Document& doc, const Command& cmd) {
  switch (cmd.kind) {
    case CommandKind::Open:
      if (doc.busy()) return fail(doc, "busy: " + doc.job_label() + " (Cancel first)");
      if (doc.background_jobs) {
        doc.start_open_job(cmd.text);
        return {true, ""};
      }
      return open(doc, cmd.text);
    case CommandKind::Quit:
      doc.quit_requested = true;
      return {true, "quit"};
    case CommandKind::SetColormap: {
      auto id = render::parse_colormap(cmd.text);
      if (!id)
        return fail(doc,
                    "unknown colour map '" + cmd.text + "' (viridis, turbo, coolwarm, grayscale)");
      doc.view.colormap = *id;
      return {true, ""};
    }
    case CommandKind::SetReversed:
      doc.view.reversed = cmd.n != 0;
      return {true, ""};
    case CommandKind::SetRange:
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
      return {true, ""};
    case CommandKind::ShowPanels:
      doc.view.show_panels = cmd.n != 0;
      return {true, ""};
    case CommandKind::SetProgressive:
      if (cmd.n < -1) return fail(doc, "progressive is on, off or a number of chunks >= 1");
      doc.view.progressive_chunks = cmd.n;
      return {true, ""};
    case CommandKind::ShowEdges:
      doc.view.show_edges = cmd.n < 0 ? !doc.view.show_edges : cmd.n != 0;
      return {true, ""};
    case CommandKind::ShowGhost:
      doc.view.ghost = cmd.n < 0 ? !doc.view.ghost : cmd.n != 0;
      return {true, ""};
    case CommandKind::SplitView:
      doc.view.split = cmd.n != 0;
      doc.fit_requested = true;
      return {true, ""};
    case CommandKind::ShowNodes:
      if (cmd.text == "none")
        doc.view.nodes = NodeDisplay::None;
      else if (cmd.text == "marked")
        doc.view.nodes = NodeDisplay::Marked;
      else if (cmd.text == "all")
        doc.view.nodes = NodeDisplay::All;
      else
        return fail(doc, "nodes: none, marked or all");
      return {true, ""};
    case CommandKind::Fit:
      doc.fit_requested = true;
      return {true, ""};
    default:
      break;
  }

  if (!doc.has_mesh()) return fail(doc, "no mesh is open");
  if (doc.busy()) {
    switch (cmd.kind) {
      case CommandKind::Open:
      case CommandKind::SetMetric:
      case CommandKind::Pin:
      case CommandKind::Unpin:
      case CommandKind::TogglePin:
      case CommandKind::PinBoundary:
      case CommandKind::UnpinAll:
      case CommandKind::PinSelection:
      case CommandKind::UnpinSelection:
      case CommandKind::LoadPins:
      case CommandKind::Undo:
      case CommandKind::Redo:
      case CommandKind::JumpToCycle:
      case CommandKind::Step:
      case CommandKind::Finish:
      case CommandKind::Reset:
        return fail(doc, "busy: " + doc.job_label() + " (Cancel first)");
      default:
        break;
    }
  }
  switch (cmd.kind) {
    case CommandKind::Export:
      return export_mesh(doc, cmd.text);
    case CommandKind::Screenshot:
      doc.pending_screenshot = cmd.text;
      return {true, ""};
    case CommandKind::SetMetric: {
      auto m = parse_metric(cmd.text);
      if (!m)
        return fail(doc, "unknown metric '" + cmd.text +
                             "' (auto, radius-ratio, mean-ratio, scaled-jacobian, min-angle)");
      doc.set_metric(*m);
      return done(doc, std::string("metric ") + metric_name(*m));
    }
    case CommandKind::Pin:
    case CommandKind::Unpin:
    case CommandKind::TogglePin:
    case CommandKind::PinBoundary:
    case CommandKind::UnpinAll:
    case CommandKind::PinSelection:
    case CommandKind::UnpinSelection:
    case CommandKind::LoadPins:
      return pin_edit(doc, cmd);
    case CommandKind::SelectBox: {
      const Mesh& mesh = doc.mesh();
      double x0 = std::min(cmd.a, cmd.c), x1 = std::max(cmd.a, cmd.c);
      double y0 = std::min(cmd.b, cmd.d), y1 = std::max(cmd.b, cmd.d);
      if (cmd.n == 0) doc.clear_selection();
      if (mesh.dim == 3) {
        // Half a mean edge of depth slack: a node on the surface it sits on is never hidden by
        // its own faces, one on the far side of a body (many edges behind) always is.
        for (size_t i : visible_nodes_in_box(mesh, doc.camera3d, doc.viewport3d, {x0, y0}, {x1, y1},
                                             0.5 * doc.mean_edge()))
          doc.set_selected(i, cmd.n != 2);
        return {true, std::to_string(doc.num_selected()) + " nodes selected"};
      }
      for (size_t i = 0; i < mesh.num_nodes(); ++i) {
        const Vec3& p = mesh.points[i];
        if (p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1) doc.set_selected(i, cmd.n != 2);
      }
      return {true, std::to_string(doc.num_selected()) + " nodes selected"};
    }
    case CommandKind::SelectRange: {
      if (!(cmd.a <= cmd.b)) return fail(doc, "select-range needs A <= B");
      const Mesh& mesh = doc.mesh();
      doc.highlight = std::array<double, 2>{cmd.a, cmd.b};
      doc.clear_selection();
      size_t count = 0;
      for (size_t e = 0; e < mesh.num_elements(); ++e) {
        double q = doc.quality()[e];
        if (q < cmd.a || q > cmd.b) continue;
        ++count;
        const uint32_t* v = mesh.element(e);
        for (int k = 0; k < mesh.element_size(e); ++k) doc.set_selected(v[k], true);
      }
      return done(doc, std::to_string(count) + " elements with quality in [" +
                           std::to_string(cmd.a) + ", " + std::to_string(cmd.b) + "], " +
                           std::to_string(doc.num_selected()) + " nodes selected");
    }
    case CommandKind::Inspect:
      if (cmd.n < 0) {
        doc.inspected.reset();
        return {true, ""};
      }
      if (size_t(cmd.n) >= doc.mesh().num_elements())
        return fail(doc, "no element " + std::to_string(cmd.n) + " (the mesh has " +
                             std::to_string(doc.mesh().num_elements()) + ", numbered from 0)");
      doc.inspected = size_t(cmd.n);
      return {true, ""};
    case CommandKind::ClearSelection:
      doc.clear_selection();
      doc.highlight.reset();
      return {true, ""};
    case CommandKind::SetMethod: {
      SmoothMethod m;
      if (!parse_method(cmd.text, &m))
        return fail(doc, "unknown method '" + cmd.text + "' (sso, getme, smart-laplace, laplace)");
      doc.smooth_options().method = m;
      return done(doc, std::string("method ") + method_name(m));
    }
    case CommandKind::SetStretch:
      if (!(cmd.a > 0 && cmd.a < 100)) return fail(doc, "stretch scale must be in (0, 100)");
      doc.smooth_options().sso.stretch = cmd.a;
      return {true, ""};
    case CommandKind::SetVariant: {
      SsoVariant v;
      if (!parse_variant(cmd.text, &v))
        return fail(doc, "unknown SSO variant '" + cmd.text + "' (default, paper)");
      doc.smooth_options().sso.variant = v;
      return done(doc, std::string("SSO variant ") + variant_name(v));
    }
    case CommandKind::SetBoundary: {
      BoundaryMode b;
      if (!parse_boundary(cmd.text, &b))
        return fail(doc, "unknown boundary mode '" + cmd.text + "' (fixed, slide)");
      doc.smooth_options().boundary.mode = b;
      return done(doc, std::string("boundary ") + boundary_name(b));
    }
    case CommandKind::SetGuard:
      doc.smooth_options().guard.enabled = cmd.n != 0;
      return {true, ""};
    case CommandKind::SetFinishPass:
      doc.smooth_options().passes.finish = cmd.n != 0;
      return {true, ""};
    case CommandKind::SetProject:
      doc.smooth_options().surface.project = cmd.n != 0;
      return done(doc, std::string("projection onto the loaded surface ") + (cmd.n ? "on" : "off"));
    case CommandKind::SetFeatureAngle: {
      if (!(cmd.a >= 0 && cmd.a <= 180))
        return fail(doc, "feature angle must be in [0, 180] degrees");
      doc.smooth_options().surface.feature_angle_deg = cmd.a;
      char line[64];
      std::snprintf(line, sizeof line, "feature angle %.1f degrees", cmd.a);
      return done(doc, line);
    }
    case CommandKind::SetMaxDeviation: {
      if (!(cmd.a >= 0 && cmd.a < 100))
        return fail(doc, "max deviation must be in [0, 100) mean edge lengths (0: off)");
      doc.smooth_options().surface.max_deviation = cmd.a;
      char line[64];
      std::snprintf(line, sizeof line, "max deviation %.4g mean edge lengths", cmd.a);
      return done(doc, line);
    }
    case CommandKind::Step: {
      if (cmd.n < 1 || cmd.n > 100000) return fail(doc, "step wants a number of cycles >= 1");
      std::vector<CycleReport> reports;
      try {
        if (doc.background_jobs) {
          doc.start_step_job(int(cmd.n));
          return {true, ""};
        }
        reports = doc.step(int(cmd.n));
      } catch (const MeshError& e) {
        doc.playing = false;
        return fail(doc, std::string("cannot smooth: ") + e.what());
      }
      const CycleReport& r = reports.back();
      double seconds = 0;
      for (const CycleReport& c : reports) seconds += c.seconds;
      char line[200];
      std::snprintf(line, sizeof line,
                    "cycle %ld: mean %.4f, min %.4f, %zu invalid, %zu reset (%.1f ms per cycle)",
                    doc.cycle(), r.mean_quality, r.min_quality, r.invalid, r.nodes_reset,
                    1000 * seconds / double(reports.size()));
      return done(doc, line);
    }
    case CommandKind::Finish: {
      FinishReport r;
      try {
        r = doc.finish();
      } catch (const MeshError& e) {
        return fail(doc, std::string("cannot smooth: ") + e.what());
      }
      char line[200];
      std::snprintf(line, sizeof line, "worst-element pass: %zu moves accepted, min %.4f -> %.4f%s",
                    r.accepted, r.min_before, r.min_after, r.skipped ? " (skipped: tangled)" : "");
      return done(doc, line);
    }
    case CommandKind::Play:
      doc.playing = true;
      return {true, ""};
    case CommandKind::Pause:
      doc.playing = false;
      return {true, ""};
    case CommandKind::TogglePlay:
      doc.playing = !doc.playing;
      return {true, ""};
    case CommandKind::Cancel:
      doc.cancel_job();
      return {true, ""};
    case CommandKind::Reset:
      doc.playing = false;
      doc.reset_to_original();
      return done(doc, "reset to the original positions");
    case CommandKind::JumpToCycle:
      if (!doc.jump_to_cycle(cmd.n))
        return fail(doc, "cycle " + std::to_string(cmd.n) + " is not in the history");
      return done(doc, "at cycle " + std::to_string(doc.cycle()));
    case CommandKind::Undo:
      if (!doc.undo()) return fail(doc, "nothing to undo");
      return done(doc, "undo (cycle " + std::to_string(doc.cycle()) + ")");
    case CommandKind::Redo:
      if (!doc.redo()) return fail(doc, "nothing to redo");
      return done(doc, "redo (cycle " + std::to_string(doc.cycle()) + ")");
    default:
      break;
  }
  return fail(doc, "internal: unhandled command");
}

}  // namespace ms::studio
