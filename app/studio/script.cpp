#include "app/studio/script.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/mesh/error.h"

namespace ms::studio {

namespace {

double number(const std::string& s, const char* what) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || s.empty())
    throw std::invalid_argument(std::string(what) + ": '" + s + "' is not a number");
  return v;
}

long integer(const std::string& s, const char* what) {
  size_t used = 0;
  long v = 0;
  try {
    v = std::stol(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || s.empty())
    throw std::invalid_argument(std::string(what) + ": '" + s + "' is not an integer");
  return v;
}

bool on_off(const std::string& s, const char* what) {
  if (s == "on" || s == "1" || s == "true") return true;
  if (s == "off" || s == "0" || s == "false") return false;
  throw std::invalid_argument(std::string(what) + ": expected on or off, got '" + s + "'");
}

ScriptLine directive(int lineno, ScriptDirective d) {
  ScriptLine l;
  l.line = lineno;
  l.directive = d;
  return l;
}

}  // namespace

const char* script_usage() {
  return "open PATH | export PATH | screenshot PATH | quit\n"
         "metric M | colormap viridis|turbo|coolwarm|grayscale | reverse on|off\n"
         "range auto|unit|LO HI | panels on|off | edges on|off | ghost on|off | split on|off\n"
         "nodes none|marked|all | fit | progressive on|off|CHUNKS (full redraw over frames)\n"
         "pin ID | unpin ID | pin-boundary | unpin-all | pin-selection | unpin-selection\n"
         "load-pins PATH | select-box X0 Y0 X1 Y1 | select-range A B | clear-selection\n"
         "inspect ELEMENT (SSO inspector)\n"
         "method sso|getme|smart-laplace|laplace | variant default|paper | stretch SIGMA\n"
         "boundary fixed|slide | "
         "guard on|off | finish-pass on|off | step [N] | finish | reset | jump CYCLE\n"
         "surfaces: project on|off | feature-angle DEG | max-deviation D (mean edge lengths)\n"
         "undo | redo | frames N (draw N frames)   (# comments; node ids are 0-based)\n"
         "interactive on|off (later lines ask as the UI does) | wait-answer | drop PATH";
}

std::optional<Command> parse_script_line(const std::string& raw) {
  std::string line = raw;
  size_t hash = line.find('#');
  if (hash != std::string::npos) line.resize(hash);
  std::istringstream ss(line);
  std::vector<std::string> w;
  for (std::string t; ss >> t;) w.push_back(t);
  if (w.empty()) return std::nullopt;
  const std::string& name = w[0];
  const size_t nargs = w.size() - 1;
  auto want = [&](size_t n, const char* usage) {
    if (nargs != n) throw std::invalid_argument("usage: " + std::string(usage));
  };
  Command c;
  auto path_arg = [&](CommandKind kind, const char* usage) {
    // Paths may contain spaces: everything after the command word.
    if (nargs == 0) throw std::invalid_argument("usage: " + std::string(usage));
    size_t start = line.find(name) + name.size();
    std::string p = line.substr(start);
    p.erase(0, p.find_first_not_of(" \t"));
    p.erase(p.find_last_not_of(" \t\r") + 1);
    c.kind = kind;
    c.text = p;
  };
  if (name == "open")
    path_arg(CommandKind::Open, "open PATH");
  else if (name == "export")
    path_arg(CommandKind::Export, "export PATH");
  else if (name == "screenshot")
    path_arg(CommandKind::Screenshot, "screenshot PATH.png");
  else if (name == "load-pins")
    path_arg(CommandKind::LoadPins, "load-pins PATH");
  else if (name == "quit") {
    want(0, "quit");
    c.kind = CommandKind::Quit;
  } else if (name == "metric") {
    want(1, "metric M");
    c.kind = CommandKind::SetMetric;
    c.text = w[1];
  } else if (name == "colormap") {
    want(1, "colormap NAME");
    c.kind = CommandKind::SetColormap;
    c.text = w[1];
  } else if (name == "reverse") {
    want(1, "reverse on|off");
    c.kind = CommandKind::SetReversed;
    c.n = on_off(w[1], "reverse");
  } else if (name == "range") {
    c.kind = CommandKind::SetRange;
    if (nargs == 1 && (w[1] == "auto" || w[1] == "unit")) {
      c.text = w[1];
    } else if (nargs == 2) {
      c.text = "fixed";
      c.a = number(w[1], "range LO");
      c.b = number(w[2], "range HI");
    } else {
      throw std::invalid_argument("usage: range auto|unit|LO HI");
    }
  } else if (name == "panels") {
    want(1, "panels on|off");
    c.kind = CommandKind::ShowPanels;
    c.n = on_off(w[1], "panels");
  } else if (name == "edges") {
    want(1, "edges on|off");
    c.kind = CommandKind::ShowEdges;
    c.n = on_off(w[1], "edges");
  } else if (name == "progressive") {
    // on: chunks per frame from the frame budget; off: the full redraw in one frame; N: exactly
    // N chunks a frame (tests: a small mesh still takes several frames).
    want(1, "progressive on|off|CHUNKS");
    c.kind = CommandKind::SetProgressive;
    if (w[1] == "on" || w[1] == "off") {
      c.n = w[1] == "on" ? 0 : -1;
    } else {
      c.n = integer(w[1], "progressive");
      if (c.n < 1) throw std::invalid_argument("progressive: chunks per frame must be >= 1");
    }
  } else if (name == "ghost") {
    want(1, "ghost on|off");
    c.kind = CommandKind::ShowGhost;
    c.n = on_off(w[1], "ghost");
  } else if (name == "split") {
    want(1, "split on|off");
    c.kind = CommandKind::SplitView;
    c.n = on_off(w[1], "split");
  } else if (name == "nodes") {
    want(1, "nodes none|marked|all");
    c.kind = CommandKind::ShowNodes;
    c.text = w[1];
  } else if (name == "fit") {
    want(0, "fit");
    c.kind = CommandKind::Fit;
  } else if (name == "pin") {
    want(1, "pin ID");
    c.kind = CommandKind::Pin;
    c.n = integer(w[1], "pin");
  } else if (name == "unpin") {
    want(1, "unpin ID");
    c.kind = CommandKind::Unpin;
    c.n = integer(w[1], "unpin");
  } else if (name == "pin-boundary") {
    want(0, "pin-boundary");
    c.kind = CommandKind::PinBoundary;
  } else if (name == "unpin-all") {
    want(0, "unpin-all");
    c.kind = CommandKind::UnpinAll;
  } else if (name == "pin-selection") {
    want(0, "pin-selection");
    c.kind = CommandKind::PinSelection;
  } else if (name == "unpin-selection") {
    want(0, "unpin-selection");
    c.kind = CommandKind::UnpinSelection;
  } else if (name == "select-box") {
    want(4, "select-box X0 Y0 X1 Y1");
    c.kind = CommandKind::SelectBox;
    c.a = number(w[1], "X0");
    c.b = number(w[2], "Y0");
    c.c = number(w[3], "X1");
    c.d = number(w[4], "Y1");
  } else if (name == "select-range") {
    want(2, "select-range A B");
    c.kind = CommandKind::SelectRange;
    c.a = number(w[1], "A");
    c.b = number(w[2], "B");
  } else if (name == "clear-selection") {
    want(0, "clear-selection");
    c.kind = CommandKind::ClearSelection;
  } else if (name == "method") {
    want(1, "method sso|getme|smart-laplace|laplace");
    c.kind = CommandKind::SetMethod;
    c.text = w[1];
  } else if (name == "stretch") {
    want(1, "stretch SIGMA");
    c.kind = CommandKind::SetStretch;
    c.a = number(w[1], "stretch");
  } else if (name == "variant") {
    want(1, "variant default|paper");
    c.kind = CommandKind::SetVariant;
    c.text = w[1];
  } else if (name == "boundary") {
    want(1, "boundary fixed|slide");
    c.kind = CommandKind::SetBoundary;
    c.text = w[1];
  } else if (name == "guard") {
    want(1, "guard on|off");
    c.kind = CommandKind::SetGuard;
    c.n = on_off(w[1], "guard");
  } else if (name == "finish-pass") {
    want(1, "finish-pass on|off");
    c.kind = CommandKind::SetFinishPass;
    c.n = on_off(w[1], "finish-pass");
  } else if (name == "project") {
    want(1, "project on|off");
    c.kind = CommandKind::SetProject;
    c.n = on_off(w[1], "project");
  } else if (name == "feature-angle") {
    want(1, "feature-angle DEG");
    c.kind = CommandKind::SetFeatureAngle;
    c.a = number(w[1], "feature-angle");
  } else if (name == "max-deviation") {
    want(1, "max-deviation D");
    c.kind = CommandKind::SetMaxDeviation;
    c.a = number(w[1], "max-deviation");
  } else if (name == "step") {
    if (nargs > 1) throw std::invalid_argument("usage: step [N]");
    c.kind = CommandKind::Step;
    c.n = nargs ? integer(w[1], "step") : 1;
    if (c.n < 1) throw std::invalid_argument("step: N must be at least 1");
  } else if (name == "finish") {
    want(0, "finish");
    c.kind = CommandKind::Finish;
  } else if (name == "reset") {
    want(0, "reset");
    c.kind = CommandKind::Reset;
  } else if (name == "jump") {
    want(1, "jump CYCLE");
    c.kind = CommandKind::JumpToCycle;
    c.n = integer(w[1], "jump");
  } else if (name == "inspect") {
    want(1, "inspect ELEMENT");
    c.kind = CommandKind::Inspect;
    c.n = integer(w[1], "inspect");
  } else if (name == "undo") {
    want(0, "undo");
    c.kind = CommandKind::Undo;
  } else if (name == "redo") {
    want(0, "redo");
    c.kind = CommandKind::Redo;
  } else
    throw std::invalid_argument("unknown command '" + name + "'");
  return c;
}

std::vector<ScriptLine> read_script(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw file_error(path, 0, "cannot open script");
  std::vector<ScriptLine> out;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    try {
      // "frames N" is the script's own: it only lets N frames be drawn (timing, animations).
      std::istringstream words(line.substr(0, line.find('#')));
      std::string first, count, extra;
      words >> first >> count;
      if (first == "frames") {
        long n = count.empty() ? -1 : integer(count, "frames");
        if (n < 1 || (words >> extra)) throw std::invalid_argument("usage: frames N (N >= 1)");
        out.push_back(directive(lineno, ScriptDirective::Frames));
        out.back().wait_frames = int(n);
        continue;
      }
      // The window's own lines: the confirmations the UI adds, and drops.
      if (first == "interactive") {
        if (count.empty() || (words >> extra))
          throw std::invalid_argument("usage: interactive on|off");
        ScriptLine l = directive(lineno, ScriptDirective::Interactive);
        l.on = on_off(count, "interactive");
        out.push_back(l);
        continue;
      }
      if (first == "wait-answer") {
        if (!count.empty()) throw std::invalid_argument("usage: wait-answer");
        out.push_back(directive(lineno, ScriptDirective::WaitAnswer));
        continue;
      }
      if (first == "drop") {
        std::string p = line.substr(0, line.find('#'));
        p.erase(0, p.find("drop") + 4);
        p.erase(0, p.find_first_not_of(" \t"));
        p.erase(p.find_last_not_of(" \t\r") + 1);
        if (p.empty()) throw std::invalid_argument("usage: drop PATH");
        ScriptLine l = directive(lineno, ScriptDirective::Drop);
        l.path = p;
        out.push_back(l);
        continue;
      }
      if (auto c = parse_script_line(line)) {
        out.push_back(directive(lineno, ScriptDirective::Command));
        out.back().command = *c;
      }
    } catch (const std::invalid_argument& e) {
      throw file_error(path, lineno, e.what());
    }
  }
  return out;
}

}  // namespace ms::studio
