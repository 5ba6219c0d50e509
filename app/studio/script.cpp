#include "app/studio/script.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/mesh/error.h"
#include "core/smoother/option_table.h"

namespace meshsmooth::studio {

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
  if (!std::isfinite(v))
    throw std::invalid_argument(std::string(what) + ": " + s + " is not a finite number");
  return v;
}

// An integer in [lo, hi]: every numeric argument is bounded, so that none wraps or makes the
// window wait for ever (issue 15: `frames 2147483648` wrapped and hung).
long integer(const std::string& s, const char* what, long lo, long hi) {
  size_t used = 0;
  long v = 0;
  bool too_big = false;
  try {
    v = std::stol(s, &used);
  } catch (const std::out_of_range&) {
    too_big = true;
  } catch (const std::exception&) {
    used = 0;
  }
  if (!too_big && (used != s.size() || s.empty()))
    throw std::invalid_argument(std::string(what) + ": '" + s + "' is not an integer");
  if (too_big || v < lo || v > hi)
    throw std::invalid_argument(std::string(what) + ": " + s + " is out of range [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

bool on_off(const std::string& s, const char* what) {
  if (s == "on" || s == "1" || s == "true") return true;
  if (s == "off" || s == "0" || s == "false") return false;
  throw std::invalid_argument(std::string(what) + ": expected on or off, got '" + s + "'");
}

// A script line without its '#' comment: its words, and everything after the first word with
// its spaces kept (a path may contain spaces).
struct Words {
  std::vector<std::string> w;
  std::string rest;
};

Words split(const std::string& raw) {
  const std::string line = raw.substr(0, raw.find('#'));
  Words words;
  std::istringstream ss(line);
  for (std::string t; ss >> t;) words.w.push_back(t);
  if (words.w.empty()) return words;
  const size_t first = line.find_first_not_of(" \t\r");
  words.rest = line.substr(first + words.w[0].size());
  words.rest.erase(0, words.rest.find_first_not_of(" \t"));
  words.rest.erase(words.rest.find_last_not_of(" \t\r") + 1);
  return words;
}

// Reads `count` numbers after the command word into a, b, c, d in turn.
void read_numbers(const std::vector<std::string>& w, size_t count, Command& c) {
  double* slots[] = {&c.a, &c.b, &c.c, &c.d};
  for (size_t i = 0; i < count; ++i) *slots[i] = number(w[i + 1], w[0].c_str());
}

// on: chunks per frame from the frame budget (0); off: the full redraw in one frame (-1); N:
// exactly N chunks a frame (tests: a small mesh still takes several frames).
long chunks(const std::string& s, const char* what) {
  if (s == "on" || s == "off") return s == "on" ? 0 : -1;
  return integer(s, what, 1, kMaxChunks);
}

// Reads the arguments after words.w[0] into `c` as `form` says; `usage` is "WORD ARGS".
void read_args(ScriptArgs form, const Words& words, const std::string& usage, Command& c) {
  const std::vector<std::string>& w = words.w;
  const size_t nargs = w.size() - 1;
  const char* what = w[0].c_str();
  const auto want = [&](size_t n) {
    if (nargs != n) throw std::invalid_argument("usage: " + usage);
  };
  switch (form) {
    case ScriptArgs::None:
      want(0);
      break;
    case ScriptArgs::Path:
      if (words.rest.empty()) throw std::invalid_argument("usage: " + usage);
      c.text = words.rest;
      break;
    case ScriptArgs::Word:
      want(1);
      c.text = w[1];
      break;
    case ScriptArgs::OnOff:
      want(1);
      c.n = on_off(w[1], what);
      break;
    case ScriptArgs::Integer:  // an id or a cycle number; -1: none (inspect)
      want(1);
      c.n = integer(w[1], what, -1, INT_MAX);
      break;
    case ScriptArgs::Number:
    case ScriptArgs::Interval:
    case ScriptArgs::Box: {
      const size_t count = form == ScriptArgs::Number ? 1 : form == ScriptArgs::Interval ? 2 : 4;
      want(count);
      read_numbers(w, count, c);
      break;
    }
    case ScriptArgs::ColourRange:
      if (nargs == 1 && (w[1] == "auto" || w[1] == "unit")) {
        c.text = w[1];
        break;
      }
      want(2);
      c.text = "fixed";
      read_numbers(w, 2, c);
      break;
    case ScriptArgs::Chunks:
      want(1);
      c.n = chunks(w[1], what);
      break;
    case ScriptArgs::Cycles:
      if (nargs > 1) throw std::invalid_argument("usage: " + usage);
      c.n = nargs ? integer(w[1], what, 1, kMaxCycles) : 1;
      break;
  }
}

std::string usage_of(const char* word, const char* args) {
  return *args ? std::string(word) + " " + args : std::string(word);
}

// Script words kept from before the option table, and the keys they name.
const std::pair<const char*, const char*> kOptionAliases[] = {{"finish-pass", "finish"}};

const OptionInfo* find_option_word(const std::string& word) {
  for (const auto& [alias, key] : kOptionAliases)
    if (word == alias) return find_option(key);
  return find_option(word);
}

// An option's value as the usage shows it.
std::string option_args(const OptionInfo& row) {
  switch (row.type) {
    case OptionType::Flag:
      return "on|off";
    case OptionType::Int:
    case OptionType::Real:
      return bounds_text(row);
    case OptionType::Choice: {
      std::string all;
      for (const std::string& c : row.choices) all += (all.empty() ? "" : "|") + c;
      return all;
    }
    case OptionType::NodeList:
      return "ID,...";
    case OptionType::RealList:
      return bounds_text(row) + ",...";
  }
  return "";
}

// "KEY VALUE": SetOption. The value's form is checked as the line is read (a typo fails before
// the window opens), its bounds by the option table when the command runs.
Command parse_option(const OptionInfo& row, const Words& words) {
  if (const char* why = Document::option_not_settable(row.key)) throw std::invalid_argument(why);
  const std::string usage = "usage: " + words.w[0] + " " + option_args(row);
  Command c;
  c.kind = CommandKind::SetOption;
  c.text = row.key;
  if (row.type == OptionType::NodeList || row.type == OptionType::RealList) {
    if (words.rest.empty()) throw std::invalid_argument(usage);
    c.value = words.rest;  // items separated by commas or blanks
    return c;
  }
  if (words.w.size() != 2) throw std::invalid_argument(usage);
  c.value = words.w[1];
  const char* what = row.key.c_str();
  if (row.type == OptionType::Flag) on_off(c.value, what);
  if (row.type == OptionType::Int)
    integer(c.value, what, LONG_MIN, LONG_MAX);  // its bounds: when it runs
  if (row.type == OptionType::Real) number(c.value, what);
  return c;
}

// A command's word, else an option's key. Where a word is both (finish), the line is the
// command when its arguments fit the command ("finish"), else the option ("finish on").
Command parse_command(const Words& words) {
  const CommandInfo* info = find_command(words.w[0]);
  const OptionInfo* option = find_option_word(words.w[0]);
  if (!info && !option) throw std::invalid_argument("unknown command '" + words.w[0] + "'");
  if (info) {
    Command c;
    c.kind = info->kind;
    try {
      read_args(info->script_args, words, usage_of(info->word, info->args), c);
      return c;
    } catch (const std::invalid_argument&) {
      if (!option) throw;
    }
  }
  return parse_option(*option, words);
}

// The lines that steer the window rather than the document, read with the commands' argument
// forms.
struct DirectiveInfo {
  ScriptDirective directive;
  const char* word;
  const char* args;
  ScriptArgs script_args;
  const char* help;
};

const DirectiveInfo kDirectives[] = {
    {ScriptDirective::Frames, "frames", "N", ScriptArgs::Integer,
     "draw N frames (at most 100000) before the next line"},
    {ScriptDirective::Interactive, "interactive", "on|off", ScriptArgs::OnOff,
     "later lines go through the UI's request path: open, quit, export ask"},
    {ScriptDirective::WaitAnswer, "wait-answer", "", ScriptArgs::None,
     "hold until the open question is answered (at most 60 s; none open: an error)"},
    {ScriptDirective::Background, "background", "on|off", ScriptArgs::OnOff,
     "step, run, finish, compare, open run as in the window; lines wait for them"},
    {ScriptDirective::Drop, "drop", "PATH", ScriptArgs::Path,
     "as if PATH were dropped onto the window"},
    {ScriptDirective::WaitFile, "wait-file", "PATH", ScriptArgs::Path,
     "hold until PATH exists (at most 60 s; tests that press keys)"},
};

const DirectiveInfo* find_directive(const std::string& word) {
  for (const DirectiveInfo& d : kDirectives)
    if (word == d.word) return &d;
  return nullptr;
}

ScriptLine parse_directive(const DirectiveInfo& d, const Words& words, int lineno) {
  Command args;
  if (d.directive != ScriptDirective::Frames)  // a count of its own bounds, read below
    read_args(d.script_args, words, usage_of(d.word, d.args), args);
  else if (words.w.size() != 2)
    throw std::invalid_argument("usage: " + usage_of(d.word, d.args));
  ScriptLine l;
  l.line = lineno;
  l.directive = d.directive;
  if (d.directive == ScriptDirective::Frames)
    l.wait_frames = int(integer(words.w[1], d.word, 1, kMaxFrames));
  l.on =
      (d.directive == ScriptDirective::Interactive || d.directive == ScriptDirective::Background) &&
      args.n != 0;
  l.path = args.text;
  return l;
}

}  // namespace

const std::string& script_usage() {
  static const std::string usage = [] {
    // The commands' "WORD ARGS", then the options' "KEY VALUE", joined by " | " in lines of at
    // most 100 columns; then the window's own lines, one a line with what they do.
    std::string text, line;
    const auto append = [&](const std::string& item) {
      if (!line.empty() && line.size() + 3 + item.size() > 100) {
        text += line + "\n";
        line.clear();
      }
      line += (line.empty() ? "" : " | ") + item;
    };
    for (const CommandInfo& c : command_table())
      if (c.word) append(usage_of(c.word, c.args));
    text += line + "\nsmoothing options (KEY VALUE; finish-pass is finish):\n";
    line.clear();
    for (const OptionInfo& row : option_table())
      if (!Document::option_not_settable(row.key)) append(row.key + " " + option_args(row));
    text += line + "\n";
    for (const DirectiveInfo& d : kDirectives) {
      std::string item = usage_of(d.word, d.args);
      item.resize(std::max<size_t>(item.size() + 2, 20), ' ');
      text += item + d.help + "\n";
    }
    return text + "# starts a comment; node and element ids are 0-based";
  }();
  return usage;
}

std::optional<std::string> script_text(const Command& c) {
  if (c.kind == CommandKind::SetOption) return c.text + " " + c.value;
  const CommandInfo* row = nullptr;
  for (const CommandInfo& r : command_table())
    if (r.kind == c.kind) row = &r;
  if (!row || !row->word) return std::nullopt;
  const std::string word = row->word;
  const auto numbers = [&](int count) {
    const double values[] = {c.a, c.b, c.c, c.d};
    std::string out = word;
    char text[32];
    for (int i = 0; i < count; ++i) {
      std::snprintf(text, sizeof text, " %.17g", values[i]);
      out += text;
    }
    return out;
  };
  switch (row->script_args) {
    case ScriptArgs::None:
      return word;
    case ScriptArgs::Path:
      if (c.text.find('#') != std::string::npos) return std::nullopt;
      return word + " " + c.text;
    case ScriptArgs::Word:
      return word + " " + c.text;
    case ScriptArgs::OnOff:
      return word + (c.n ? " on" : " off");
    case ScriptArgs::Integer:
    case ScriptArgs::Cycles:
      return word + " " + std::to_string(c.n);
    case ScriptArgs::Number:
      return numbers(1);
    case ScriptArgs::Interval:
      return numbers(2);
    case ScriptArgs::Box:
      return numbers(4);
    case ScriptArgs::ColourRange:
      return c.text == "fixed" ? numbers(2) : word + " " + c.text;
    case ScriptArgs::Chunks:
      return word + (c.n == 0 ? " on" : c.n < 0 ? " off" : " " + std::to_string(c.n));
  }
  return std::nullopt;
}

std::optional<Command> parse_script_line(const std::string& line) {
  const Words words = split(line);
  if (words.w.empty()) return std::nullopt;
  return parse_command(words);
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
      const Words words = split(line);
      if (words.w.empty()) continue;
      if (const DirectiveInfo* d = find_directive(words.w[0])) {
        out.push_back(parse_directive(*d, words, lineno));
        continue;
      }
      ScriptLine l;
      l.line = lineno;
      l.command = parse_command(words);
      out.push_back(l);
    } catch (const std::invalid_argument& e) {
      throw file_error(path, lineno, e.what());
    }
  }
  return out;
}

}  // namespace meshsmooth::studio
