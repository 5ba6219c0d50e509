// Panels about quality: smoothing controls, the histogram with range selection, statistics with
// the convergence plot, and the SSO inspector.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <optional>
#include <string>

#include "app/studio/inspector.h"
#include "app/studio/ui_state.h"
#include "core/smoother/option_table.h"

namespace meshsmooth::studio {

namespace {

ImU32 to_imgui(render::Rgb c, int alpha = 255) {
  return IM_COL32(int(std::lround(c.r * 255)), int(std::lround(c.g * 255)),
                  int(std::lround(c.b * 255)), alpha);
}

Command cmd(CommandKind k, std::string text = {}) {
  Command c;
  c.kind = k;
  c.text = std::move(text);
  return c;
}

Command cmd_n(CommandKind k, long n) {
  Command c = cmd(k);
  c.n = n;
  return c;
}

// A slider of a numeric option over the row's slider span; Ctrl+click types any value, which
// the option table then checks against the row's full bounds.
void option_slider(const char* label, const OptionInfo& row, const std::string& shown,
                   std::string* chosen) {
  if (row.type == OptionType::Int) {
    int v = std::stoi(shown);
    if (ImGui::SliderInt(label, &v, int(row.slider_min), int(row.slider_max)))
      *chosen = std::to_string(v);
    return;
  }
  float v = std::stof(shown);
  if (!ImGui::SliderFloat(label, &v, float(row.slider_min), float(row.slider_max), "%.3g")) return;
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", double(v));  // the float exactly
  *chosen = text;
}

// One smoothing option's control, from its row of the option table: a combo of a choice's
// values, a checkbox for a flag, a slider over the bounds for a number (none for a list), the
// row's help as the tooltip. It shows the option's value in `shown`; a change is a SetOption
// command.
void option_control(const char* label, const char* key, const SmoothOptions& shown,
                    std::vector<Command>& out) {
  const OptionInfo& row = *find_option(key);
  const std::string value = option_value(shown, key);
  std::string chosen;
  if (row.type == OptionType::Choice) {
    if (ImGui::BeginCombo(label, value.c_str())) {
      for (const std::string& c : row.choices)
        if (ImGui::Selectable(c.c_str(), c == value)) chosen = c;
      ImGui::EndCombo();
    }
  } else if (row.type == OptionType::Flag) {
    bool on = value == "on";
    if (ImGui::Checkbox(label, &on)) chosen = on ? "on" : "off";
  } else if (row.type == OptionType::Int || row.type == OptionType::Real) {
    option_slider(label, row, value, &chosen);
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", row.help.c_str());
  if (chosen.empty()) return;
  Command c = cmd(CommandKind::SetOption, key);
  c.value = chosen;
  out.push_back(c);
}

// Step, play and reset, where the cycles run, and the running job's progress.
void cycle_controls(const Document& doc, std::vector<Command>& out) {
  if (ImGui::Button("Step (S)")) out.push_back(cmd_n(CommandKind::Step, 1));
  ImGui::SameLine();
  if (ImGui::Button("Step x10")) out.push_back(cmd_n(CommandKind::Step, 10));
  ImGui::SameLine();
  if (ImGui::Button("x100")) out.push_back(cmd_n(CommandKind::Step, 100));
  ImGui::SameLine();
  if (ImGui::Button(doc.playing ? "Pause" : "Play")) out.push_back(cmd(CommandKind::TogglePlay));
  ImGui::SameLine();
  if (ImGui::Button("Reset")) out.push_back(cmd(CommandKind::Reset));
  ImGui::Text("cycle %ld%s", doc.cycle(), doc.playing ? "  (playing)" : "");
  // One line: where the cycles run; why not on the GPU is the tooltip.
  const std::string& device = doc.cycle_device();
  const size_t why = device.find(" (");
  ImGui::SameLine();
  ImGui::TextDisabled("on %s",
                      device.empty() ? "(the first cycle decides)" : device.substr(0, why).c_str());
  if (why != std::string::npos && ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", device.substr(why + 2, device.size() - why - 3).c_str());
  ImGui::SameLine();
  // A small button: the line keeps a text line's height, so the sidebar fits 1600x1000.
  if (ImGui::SmallButton("Compare methods")) out.push_back(cmd(CommandKind::Compare));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the whole default run of SSO, GETMe and the two Laplacians from the "
        "current state, as meshsmooth smooth --method X runs each, side by side");
  if (doc.busy() && doc.job_label().rfind("reading ", 0) != 0) {
    auto [done, total] = doc.job_progress();
    char label[96];
    if (doc.job_indeterminate())  // the worst-element pass: no partial progress, a moving bar
      std::snprintf(label, sizeof label, "%s", doc.job_label().c_str());
    else if (doc.job_label() == "cycles")
      std::snprintf(label, sizeof label, "%d / %d cycles", done, total);
    else  // the default run may stop before its cycle limit; its passes follow
      std::snprintf(label, sizeof label, "%s: cycle %d (at most %d), then the passes",
                    doc.job_label().c_str(), done, total);
    const float fraction = doc.job_indeterminate() ? float(std::fmod(ImGui::GetTime(), 1.0))
                           : total                 ? float(done) / float(total)
                                                   : 0.0f;
    ImGui::ProgressBar(fraction, ImVec2(-70, 0), label);
    ImGui::SameLine();
    // The worst-element pass runs to its end; cycles stop after the current one.
    if (!doc.job_indeterminate() && ImGui::Button("Cancel"))
      out.push_back(cmd(CommandKind::Cancel));
  }
}

}  // namespace

void refresh_quality_views(const Document& doc, UiState& ui) {
  if (!doc.has_mesh()) return;
  if (ui.cached_quality_rev == doc.revisions().quality && ui.cached_mesh == &doc.mesh() &&
      ui.cached_fit_to_data == doc.view.histogram_fit_to_data)
    return;
  ui.cached_quality_rev = doc.revisions().quality;
  ui.cached_mesh = &doc.mesh();
  ui.cached_fit_to_data = doc.view.histogram_fit_to_data;
  ui.stats = quality_stats(doc.mesh(), doc.quality());
  ui.histogram = bin_quality(doc.quality(), doc.view.histogram_fit_to_data, kHistogramBins);
}

void smoothing_panel(const Document& doc, UiState&, std::vector<Command>& out) {
  if (!ImGui::CollapsingHeader("Smoothing", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const SmoothOptions& o = doc.smooth_options();
  option_control("Method", "method", o, out);
  option_control("Metric", "metric", o, out);
  if (o.method == SmoothMethod::Sso) {
    option_control("Variant", "variant", o, out);
    // 0 means "the variant's default" in the engine; the slider shows the value in effect.
    option_control("Stretch sigma", "stretch", effective_options(o), out);
  }
  option_control("Boundary", "boundary", o, out);
  option_control("Validity guard", "guard", o, out);
  ImGui::SameLine();
  if (ImGui::Button("Worst-element pass")) out.push_back(cmd(CommandKind::Finish));
  ImGui::SameLine();
  // The whole default run, as `meshsmooth smooth` runs it.
  if (ImGui::Button("Full run")) out.push_back(cmd(CommandKind::Run));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the default run: cycles until the mean stops rising, the worst-element "
        "pass and the polish, as meshsmooth smooth runs them; one undo step");
  if (doc.mesh().dim == 3) {
    // Surface options (SSO-QEM, core/surface/sso_surface.h); the paper variant ignores all three.
    option_control("Project onto loaded surface", "project", o, out);
    option_control("Feature angle", "feature-angle", o, out);
    option_control("Max deviation", "max-deviation", o, out);
  }
  cycle_controls(doc, out);
}

namespace {

// The histogram's rectangle: the invalid elements' bar at the left, then the bins over the
// histogram's span [lo, hi], with the quality axis (ticks and labels) below them.
struct HistogramArea {
  ImVec2 p;
  float w, h;  ///< the bars' area (the axis is drawn below it)
  double lo = 0, hi = 1;
  static constexpr float kInvalidWidth = 12, kGap = 6, kAxisHeight = 30;
  float x0() const { return p.x + kInvalidWidth + kGap; }
  float bins_width() const { return w - kInvalidWidth - kGap; }
  float x_at(double q) const { return x0() + float((q - lo) / (hi - lo)) * bins_width(); }
  double q_at(float x) const {
    return std::clamp(lo + double(x - x0()) / bins_width() * (hi - lo), lo, hi);
  }
};

void draw_histogram_bars(const Document& doc, const UiState& ui, const HistogramArea& area) {
  const QualityHistogram& hist = ui.histogram;
  const ImVec2 p = area.p;
  const float w = area.w, h = area.h, x0 = area.x0();
  const float bw = area.bins_width() / float(hist.counts.size());
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p, ImVec2(p.x + w, p.y + h), IM_COL32(25, 25, 28, 255));
  size_t peak = std::max<size_t>(1, hist.invalid);
  for (size_t c : hist.counts) peak = std::max(peak, c);
  auto height = [&](size_t c) {
    if (c == 0) return 0.0f;
    double f = doc.view.histogram_log ? std::log1p(double(c)) / std::log1p(double(peak))
                                      : double(c) / double(peak);
    return float(f * (h - 4));
  };
  const auto range = doc.color_range();
  const auto& hl = doc.view.highlight;
  for (size_t b = 0; b < hist.counts.size(); ++b) {
    const double lo = hist.lo + double(b) * hist.bin_width(), hi = lo + hist.bin_width();
    const bool lit = !hl || (hi > (*hl)[0] && lo < (*hl)[1]);
    render::Rgb c =
        render::quality_color(doc.view.colormap, doc.view.reversed, range, 0.5 * (lo + hi));
    float bh = height(hist.counts[b]);
    dl->AddRectFilled(ImVec2(x0 + float(b) * bw, p.y + h - bh),
                      ImVec2(x0 + float(b + 1) * bw - 1, p.y + h), to_imgui(c, lit ? 255 : 70));
  }
  dl->AddRectFilled(ImVec2(p.x, p.y + h - height(hist.invalid)),
                    ImVec2(p.x + HistogramArea::kInvalidWidth, p.y + h),
                    to_imgui(render::kInvalidColor));
  // The count scale: the peak at the top left.
  char peak_text[32];
  std::snprintf(peak_text, sizeof peak_text, "%zu%s", peak, doc.view.histogram_log ? " (log)" : "");
  dl->AddText(ImVec2(x0 + 2, p.y + 1), IM_COL32(170, 170, 170, 255), peak_text);
}

// Below the bars: the colour range as a strip of the colour map between its ends (where it
// falls inside the span), then the quality axis with its ticks and labels.
void draw_histogram_axis(const Document& doc, const HistogramArea& area) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float y = area.p.y + area.h, right = area.x0() + area.bins_width();
  const auto range = doc.color_range();
  const float ra = std::clamp(area.x_at(range[0]), area.x0(), right);
  const float rb = std::clamp(area.x_at(range[1]), area.x0(), right);
  constexpr int kStrip = 32;
  for (int i = 0; i < kStrip && rb > ra; ++i) {
    const float xa = ra + (rb - ra) * float(i) / kStrip,
                xb = ra + (rb - ra) * float(i + 1) / kStrip;
    const double q = area.q_at(0.5f * (xa + xb));
    dl->AddRectFilled(ImVec2(xa, y + 2), ImVec2(xb, y + 6),
                      to_imgui(render::quality_color(doc.view.colormap, doc.view.reversed, range,
                                                     std::max(q, 1e-12))));
  }
  for (double end : {range[0], range[1]}) {
    const float x = area.x_at(end);
    if (x >= area.x0() - 0.5f && x <= right + 0.5f)
      dl->AddLine(ImVec2(x, area.p.y), ImVec2(x, y + 6), IM_COL32(255, 255, 255, 210), 1.0f);
  }
  const ImU32 axis = IM_COL32(200, 200, 200, 255);
  dl->AddLine(ImVec2(area.x0(), y + 8), ImVec2(right, y + 8), axis);
  const double step = tick_step(area.lo, area.hi, 5);
  const int digits = std::clamp(int(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
  for (double t : axis_ticks(area.lo, area.hi, 5)) {
    const float x = area.x_at(t);
    dl->AddLine(ImVec2(x, y + 8), ImVec2(x, y + 12), axis);
    char label[16];
    std::snprintf(label, sizeof label, "%.*f", digits, t);
    const float tw = ImGui::CalcTextSize(label).x;
    dl->AddText(ImVec2(std::clamp(x - tw / 2, area.p.x, right - tw), y + 13), axis, label);
  }
}

// A drag across the histogram selects a quality range (snapped to whole bins, so that the
// selection is what the bars show); hovering shows a bin's range and count.
void histogram_drag(const UiState& ui, std::optional<double>& drag_start, const HistogramArea& area,
                    bool hovered, std::vector<Command>& out) {
  const QualityHistogram& hist = ui.histogram;
  const ImVec2 m = ImGui::GetIO().MousePos;
  const double width = hist.bin_width();
  const long last = long(hist.counts.size()) - 1;
  auto bin_at = [&](double q) { return std::clamp(long((q - hist.lo) / width), 0L, last); };
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) drag_start = area.q_at(m.x);
  if (drag_start) {
    double a = *drag_start, b = area.q_at(m.x);
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(area.x_at(std::min(a, b)), area.p.y),
                                              ImVec2(area.x_at(std::max(a, b)), area.p.y + area.h),
                                              IM_COL32(255, 255, 255, 50));
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
      Command c = cmd(CommandKind::SelectRange);
      c.a = hist.lo + double(bin_at(std::min(a, b))) * width;
      c.b = hist.lo + double(bin_at(std::max(a, b)) + 1) * width;
      out.push_back(c);
      drag_start.reset();
    }
  } else if (hovered) {
    if (m.x < area.x0()) {
      ImGui::SetTooltip("invalid (q <= 0): %zu elements", hist.invalid);
    } else {
      const long b = bin_at(area.q_at(m.x));
      const double lo = hist.lo + double(b) * width;
      ImGui::SetTooltip(
          "quality [%.3f, %.3f%c: %zu elements\n(drag to select a range; white lines: the "
          "colour range)",
          lo, lo + width, b == last ? ']' : ')', hist.counts[size_t(b)]);
    }
  }
}

void stats_table(const QualityStats& s) {
  if (!ImGui::BeginTable("stats", 6, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg))
    return;
  // Weights given, not measured: a proportional table measures its contents on its first frame
  // and draws that frame with every column one character wide ("n c m m m i").
  const char* headers[] = {"n", "count", "mean", "min", "max", "invalid"};
  const float weights[] = {0.7f, 1.2f, 1.0f, 1.0f, 1.0f, 1.1f};
  for (int i = 0; i < 6; ++i)
    ImGui::TableSetupColumn(headers[i], ImGuiTableColumnFlags_WidthStretch, weights[i]);
  ImGui::TableHeadersRow();
  auto row = [](const char* name, const QualitySummary& q) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    ImGui::TableNextColumn();
    ImGui::Text("%zu", q.count);
    ImGui::TableNextColumn();
    ImGui::Text("%.3f", q.mean);
    ImGui::TableNextColumn();
    ImGui::Text("%.3f", q.min);
    ImGui::TableNextColumn();
    ImGui::Text("%.3f", q.max);
    ImGui::TableNextColumn();
    if (q.invalid)
      ImGui::TextColored(ImVec4(1, 0.3f, 1, 1), "%zu", q.invalid);
    else
      ImGui::TextUnformatted("0");
  };
  row("all", s.total);
  for (const auto& [size, q] : s.by_size) row(std::to_string(size).c_str(), q);
  ImGui::EndTable();
}

// Surfaces: the geometric error at the current cycle.
void geometric_error_line(const Document& doc) {
  if (!doc.measures_geometric_error()) return;
  const ConvergencePoint* now = nullptr;
  for (const ConvergencePoint& c : doc.convergence())
    if (c.cycle == doc.cycle() && c.geometric_error >= 0) now = &c;
  if (now)
    ImGui::Text("geometric error %.4f", now->geometric_error);
  else
    ImGui::TextDisabled("geometric error: not measured");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "two-sided Hausdorff distance to the surface as loaded / its mean edge\n"
        "length, measured after every cycle; coarse: sampled at %.2f edge\n"
        "(meshsmooth compare: 0.05)",
        doc.geometric_error_spacing_fraction());
}

// The convergence plot's rectangle, its plotting area inside the axes' margins, and its scales:
// cycles 0..last across, quality lo..hi up on the left axis, and for surfaces the geometric
// error 0..error_top on the right axis.
struct ConvergenceArea {
  ImVec2 p;
  float w, h;
  float left = 36, right = 8, top = 24, bottom = 18;
  double lo = 1, hi = 0, last = 0, error_top = 0;
  float x0() const { return p.x + left; }
  float x1() const { return p.x + w - right; }
  float y0() const { return p.y + top; }
  float y1() const { return p.y + h - bottom; }
  float x_at(double cycle) const {
    return x0() + float(cycle / std::max(1.0, last)) * (x1() - x0());
  }
  ImVec2 at(long cycle, double q) const {
    return ImVec2(x_at(double(cycle)), y1() - float((q - lo) / (hi - lo)) * (y1() - y0()));
  }
  ImVec2 error_at(long cycle, double g) const {
    return ImVec2(x_at(double(cycle)), y1() - float(g / error_top) * (y1() - y0()));
  }
};

int tick_digits(double step) {
  return std::clamp(int(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
}

// The axes: cycles along the bottom, quality on the left, the geometric error on the right
// (surfaces), each with its ticks, labels and name.
void draw_convergence_axes(const ConvergenceArea& area, bool plot_error) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImU32 axis = IM_COL32(200, 200, 200, 255), grid = IM_COL32(60, 60, 66, 255);
  const ImU32 error_colour = IM_COL32(80, 200, 255, 255);
  const float th = ImGui::GetTextLineHeight();
  dl->AddLine(ImVec2(area.x0(), area.y1()), ImVec2(area.x1(), area.y1()), axis);
  dl->AddLine(ImVec2(area.x0(), area.y0()), ImVec2(area.x0(), area.y1()), axis);
  char label[32];
  const double q_step = tick_step(area.lo, area.hi, 4);
  for (double t : axis_ticks(area.lo, area.hi, 4)) {
    const float y = area.at(0, t).y;
    dl->AddLine(ImVec2(area.x0() - 4, y), ImVec2(area.x0(), y), axis);
    dl->AddLine(ImVec2(area.x0() + 1, y), ImVec2(area.x1(), y), grid);
    std::snprintf(label, sizeof label, "%.*f", tick_digits(q_step), t);
    dl->AddText(ImVec2(area.x0() - 6 - ImGui::CalcTextSize(label).x, y - th / 2), axis, label);
  }
  // Whole cycles only.
  const double c_step = std::max(1.0, std::ceil(tick_step(0, area.last, 5)));
  for (double c = 0; c <= area.last + 1e-9; c += c_step) {
    const float x = area.x_at(c);
    dl->AddLine(ImVec2(x, area.y1()), ImVec2(x, area.y1() + 4), axis);
    std::snprintf(label, sizeof label, "%.0f", c);
    const float tw = ImGui::CalcTextSize(label).x;
    dl->AddText(ImVec2(std::min(x - tw / 2, area.x1() - tw), area.y1() + 4), axis, label);
  }
  dl->AddText(ImVec2(area.p.x, area.p.y), axis, "quality");
  // The legend between the axes' names: the lines' colours.
  const float legend_x = area.p.x + ImGui::CalcTextSize("quality  ").x;
  dl->AddText(ImVec2(legend_x, area.p.y), IM_COL32(240, 240, 240, 255), "mean");
  dl->AddText(ImVec2(legend_x + ImGui::CalcTextSize("mean ").x, area.p.y),
              IM_COL32(255, 150, 40, 255), "min");
  const char* cycle_name = "cycle";
  dl->AddText(ImVec2(0.5f * (area.x0() + area.x1() - ImGui::CalcTextSize(cycle_name).x),
                     area.y1() + 4 + th),
              axis, cycle_name);
  if (!plot_error) return;
  dl->AddLine(ImVec2(area.x1(), area.y0()), ImVec2(area.x1(), area.y1()), error_colour);
  const double e_step = tick_step(0, area.error_top, 4);
  for (double t : axis_ticks(0, area.error_top, 4)) {
    const float y = area.error_at(0, t).y;
    dl->AddLine(ImVec2(area.x1(), y), ImVec2(area.x1() + 4, y), error_colour);
    std::snprintf(label, sizeof label, "%.*f", tick_digits(e_step), t);
    dl->AddText(ImVec2(area.x1() + 6, y - th / 2), error_colour, label);
  }
  const char* error_name = "geom. error";
  dl->AddText(ImVec2(area.p.x + area.w - ImGui::CalcTextSize(error_name).x, area.p.y), error_colour,
              error_name);
}

void draw_convergence_lines(const Document& doc, const ConvergenceArea& area, bool plot_error) {
  const auto& conv = doc.convergence();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(area.p, ImVec2(area.p.x + area.w, area.p.y + area.h),
                    IM_COL32(25, 25, 28, 255));
  draw_convergence_axes(area, plot_error);
  for (size_t i = 1; i < conv.size(); ++i) {
    dl->AddLine(area.at(conv[i - 1].cycle, conv[i - 1].mean), area.at(conv[i].cycle, conv[i].mean),
                IM_COL32(240, 240, 240, 255), 1.5f);
    dl->AddLine(area.at(conv[i - 1].cycle, conv[i - 1].min), area.at(conv[i].cycle, conv[i].min),
                IM_COL32(255, 150, 40, 255), 1.5f);
  }
  if (plot_error)
    for (size_t i = 1; i < conv.size(); ++i)
      if (conv[i - 1].geometric_error >= 0 && conv[i].geometric_error >= 0)
        dl->AddLine(area.error_at(conv[i - 1].cycle, conv[i - 1].geometric_error),
                    area.error_at(conv[i].cycle, conv[i].geometric_error),
                    IM_COL32(80, 200, 255, 255), 1.5f);
  const float now = area.x_at(double(doc.cycle()));
  dl->AddLine(ImVec2(now, area.y0()), ImVec2(now, area.y1()), IM_COL32(0, 220, 255, 160));
}

// Hovering the plot shows a cycle's figures; a click jumps there.
void convergence_hover(const Document& doc, const ConvergenceArea& area,
                       std::vector<Command>& out) {
  if (!ImGui::IsItemHovered()) return;
  const auto& conv = doc.convergence();
  const float mx = ImGui::GetIO().MousePos.x;
  long cycle = std::lround((mx - area.x0()) / (area.x1() - area.x0()) * area.last);
  cycle = std::clamp(cycle, 0L, long(area.last));
  const ConvergencePoint& c = conv[size_t(std::min<long>(cycle, long(conv.size()) - 1))];
  if (c.geometric_error >= 0)
    ImGui::SetTooltip(
        "cycle %ld: mean %.4f, min %.4f, %zu invalid, geometric error %.4f\nclick to go there",
        c.cycle, c.mean, c.min, c.invalid, c.geometric_error);
  else
    ImGui::SetTooltip("cycle %ld: mean %.4f, min %.4f, %zu invalid\nclick to go there", c.cycle,
                      c.mean, c.min, c.invalid);
  if (ImGui::IsItemClicked()) out.push_back(cmd_n(CommandKind::JumpToCycle, cycle));
}

// Convergence: mean (white) and min (orange) quality against cycle, and for surfaces the
// geometric error (cyan, on its own axis at the right); click to jump there.
void convergence_plot(const Document& doc, std::vector<Command>& out) {
  const auto& conv = doc.convergence();
  if (conv.size() < 2) {
    ImGui::TextDisabled("convergence plot after the first cycle");
    return;
  }
  ConvergenceArea area{ImGui::GetCursorScreenPos(), ImGui::GetContentRegionAvail().x, 115};
  area.bottom = 20 + ImGui::GetTextLineHeight();  // tick labels, then the axis's name
  ImGui::InvisibleButton("conv", ImVec2(area.w, area.h));
  double error_max = 0;
  for (const ConvergencePoint& c : conv) {
    area.lo = std::min(area.lo, std::max(c.min, -1.0));
    area.hi = std::max(area.hi, c.mean);
    error_max = std::max(error_max, c.geometric_error);
  }
  // Rounded out to the ticks, so the axis ends on labelled values.
  const double q_step = tick_step(area.lo, std::max(area.hi, area.lo + 1e-3), 4);
  area.lo = std::max(-1.0, std::floor(area.lo / q_step) * q_step);
  area.hi = std::min(1.0, std::ceil(area.hi / q_step) * q_step);
  if (!(area.hi > area.lo)) area.lo = area.hi - q_step;
  area.last = double(conv.back().cycle);
  const bool plot_error = doc.measures_geometric_error() && error_max > 0;
  if (plot_error) {
    const double e_step = tick_step(0, error_max, 4);
    area.error_top = std::ceil(error_max / e_step * (1 - 1e-9)) * e_step;
    area.right = 44;
  }
  draw_convergence_lines(doc, area, plot_error);
  convergence_hover(doc, area, out);
}

}  // namespace

void histogram_panel(const Document& doc, UiState& ui, std::vector<Command>& out) {
  if (!ImGui::CollapsingHeader("Histogram", ImGuiTreeNodeFlags_DefaultOpen)) return;
  bool log_counts = doc.view.histogram_log, fit = doc.view.histogram_fit_to_data;
  if (ImGui::Checkbox("log counts", &log_counts)) {
    Command c = cmd(CommandKind::HistogramLog);
    c.n = log_counts;
    out.push_back(c);
  }
  ImGui::SameLine();
  if (ImGui::Checkbox("fit to data", &fit))
    out.push_back(cmd(CommandKind::HistogramRange, fit ? "data" : "unit"));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("bins over the data's span (rounded to the ticks), or over [0, 1]");
  // The colour range one click away: fixed [0, 1] (the default) or the data's percentiles.
  const auto mode = doc.view.range.mode;
  ImGui::TextUnformatted("colours");
  ImGui::SameLine();
  if (ImGui::RadioButton("[0, 1]", mode == render::ColorRange::Mode::Unit))
    out.push_back(cmd(CommandKind::SetRange, "unit"));
  ImGui::SameLine();
  if (ImGui::RadioButton("1st-99th percentile", mode == render::ColorRange::Mode::Auto))
    out.push_back(cmd(CommandKind::SetRange, "auto"));
  HistogramArea area{ImGui::GetCursorScreenPos(), ImGui::GetContentRegionAvail().x, 80};
  area.lo = ui.histogram.lo;
  area.hi = ui.histogram.hi;
  ImGui::InvisibleButton("hist", ImVec2(area.w, area.h + HistogramArea::kAxisHeight));
  const bool hovered = ImGui::IsItemHovered();
  draw_histogram_bars(doc, ui, area);
  draw_histogram_axis(doc, area);
  histogram_drag(ui, ui.histogram_drag_start, area, hovered, out);
  if (const auto& hl = doc.view.highlight) {
    ImGui::Text("selected [%.3f, %.3f], %zu nodes", (*hl)[0], (*hl)[1], doc.num_selected());
    if (ImGui::Button("Pin these nodes")) out.push_back(cmd(CommandKind::PinSelection));
    ImGui::SameLine();
    if (ImGui::Button("Clear range")) out.push_back(cmd(CommandKind::ClearSelection));
  }
}

void statistics_panel(const Document& doc, UiState& ui, std::vector<Command>& out) {
  if (!ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Text("%zu nodes, %zu elements, metric %s", doc.mesh().num_nodes(),
              doc.mesh().num_elements(), metric_name(doc.metric()));
  stats_table(ui.stats);
  if (!ui.stats.total.worst.empty()) {
    const uint32_t worst = ui.stats.total.worst.front();
    char label[64];
    std::snprintf(label, sizeof label, "Inspect worst (%u)", worst);
    if (ImGui::Button(label)) out.push_back(cmd_n(CommandKind::Inspect, long(worst)));
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "element %u: the inspector says what limits it, and whether smoothing can lift it",
          worst);
    if (doc.measures_geometric_error()) ImGui::SameLine();  // one line for both: the panel fits
  }
  geometric_error_line(doc);
  convergence_plot(doc, out);
}

namespace {
// One colour per method in the overlay and the table (Okabe-Ito: told apart by colour-blind
// eyes too), in kComparedMethods' order.
const ImU32 kMethodColors[] = {IM_COL32(230, 159, 0, 255), IM_COL32(86, 180, 233, 255),
                               IM_COL32(0, 158, 115, 255), IM_COL32(204, 121, 167, 255)};

ImU32 method_color(SmoothMethod m) {
  for (size_t i = 0; i < std::size(kComparedMethods); ++i)
    if (kComparedMethods[i] == m) return kMethodColors[i];
  return IM_COL32_WHITE;
}

// The methods' histograms as outlines over one span (the union of their data, rounded to the
// ticks as the histogram's "fit to data"), with the quality axis.
void draw_comparison_histograms(const std::vector<MethodOutcome>& methods) {
  std::vector<double> ends;
  for (const MethodOutcome& o : methods)
    if (o.error.empty() && o.stats.total.max > 0)
      ends.insert(ends.end(), {std::max(o.stats.total.min, 1e-9), o.stats.total.max});
  if (ends.empty()) return;
  const QualityHistogram span = bin_quality(ends, true, 1);
  std::vector<QualityHistogram> hists;
  size_t peak = 1;
  for (const MethodOutcome& o : methods) {
    hists.push_back(bin_quality_over(o.quality, span.lo, span.hi, kHistogramBins));
    for (size_t c : hists.back().counts) peak = std::max(peak, c);
  }
  HistogramArea area{ImGui::GetCursorScreenPos(), ImGui::GetContentRegionAvail().x, 80};
  area.lo = span.lo;
  area.hi = span.hi;
  ImGui::Dummy(ImVec2(area.w, area.h + HistogramArea::kAxisHeight));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(area.p, ImVec2(area.p.x + area.w, area.p.y + area.h),
                    IM_COL32(25, 25, 28, 255));
  const float bw = area.bins_width() / float(kHistogramBins);
  for (size_t m = 0; m < methods.size(); ++m) {
    if (!methods[m].error.empty()) continue;
    std::vector<ImVec2> line;
    for (size_t b = 0; b < hists[m].counts.size(); ++b) {
      const float y =
          area.p.y + area.h - float(double(hists[m].counts[b]) / double(peak)) * (area.h - 4);
      line.push_back(ImVec2(area.x0() + float(b) * bw, y));  // a step outline of the bars
      line.push_back(ImVec2(area.x0() + float(b + 1) * bw, y));
    }
    dl->AddPolyline(line.data(), int(line.size()), method_color(methods[m].method), 0, 2.0f);
  }
  char peak_text[32];
  std::snprintf(peak_text, sizeof peak_text, "%zu", peak);
  dl->AddText(ImVec2(area.x0() + 2, area.p.y + 1), IM_COL32(170, 170, 170, 255), peak_text);
  for (double t : axis_ticks(area.lo, area.hi, 5)) {
    const float x = area.x_at(t);
    dl->AddLine(ImVec2(x, area.p.y + area.h), ImVec2(x, area.p.y + area.h + 4),
                IM_COL32(170, 170, 170, 255));
    char label[16];
    std::snprintf(label, sizeof label, "%.*f", tick_digits(tick_step(area.lo, area.hi, 5)), t);
    const float tw = ImGui::CalcTextSize(label).x;
    dl->AddText(
        ImVec2(std::clamp(x - tw / 2, area.p.x, area.p.x + area.w - tw), area.p.y + area.h + 5),
        IM_COL32(170, 170, 170, 255), label);
  }
}
// One row per method: mean, min and invalid, and "keep".
void comparison_table(const std::vector<MethodOutcome>& methods, std::vector<Command>& out) {
  if (!ImGui::BeginTable("methods", 5, ImGuiTableFlags_SizingStretchProp)) return;
  for (const char* h : {"method", "mean", "min", "invalid", ""}) ImGui::TableSetupColumn(h);
  ImGui::TableHeadersRow();
  for (const MethodOutcome& o : methods) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::PushStyleColor(ImGuiCol_Text, method_color(o.method));
    ImGui::TextUnformatted(method_name(o.method));
    ImGui::PopStyleColor();
    if (!o.error.empty()) {
      ImGui::TableNextColumn();
      ImGui::TextDisabled("not run");
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", o.error.c_str());
      continue;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%zu cycles, %.2f s", o.cycles.size(), o.seconds);
    ImGui::TableNextColumn();
    ImGui::Text("%.4f", o.stats.total.mean);
    ImGui::TableNextColumn();
    ImGui::Text("%.4f", o.stats.total.min);
    ImGui::TableNextColumn();
    ImGui::Text("%zu", o.stats.total.invalid);
    ImGui::TableNextColumn();
    ImGui::PushID(int(o.method));
    if (ImGui::SmallButton("keep")) out.push_back(cmd(CommandKind::Keep, method_name(o.method)));
    ImGui::PopID();
  }
  ImGui::EndTable();
}
}  // namespace

void comparison_panel(const Document& doc, UiState& ui, std::vector<Command>& out) {
  const std::vector<MethodOutcome>& methods = doc.comparison();
  if (doc.comparison_revision() != ui.comparison_seen) {  // the user asked for it: show it
    ui.comparison_seen = doc.comparison_revision();
    ui.comparison_open = true;
  }
  if (methods.empty() || !ui.comparison_open) return;
  // A window at the bottom right of the view (the inspector takes the top right), of a fixed
  // size so that it is whole on its first frame.
  constexpr float kWidth = 360, kHeight = 272;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - kWidth - 8, display.y - kHeight - 8),
                          ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kWidth, kHeight));
  const bool shown = ImGui::Begin(
      "Methods side by side", &ui.comparison_open,
      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings);
  if (shown) {
    ImGui::TextDisabled("the default run of each, from cycle %ld", doc.comparison_cycle());
    draw_comparison_histograms(methods);
    comparison_table(methods, out);
  }
  ImGui::End();
}

void worst_panel(const Document& doc, UiState& ui, std::vector<Command>& out) {
  ui.worst_open = ImGui::CollapsingHeader("Worst elements");
  if (!ui.worst_open) return;
  const std::vector<WorstElement>& worst = doc.worst_elements();
  if (worst.empty()) {
    ImGui::TextDisabled(doc.busy() ? "listed once the cycles end" : "(none)");
    return;
  }
  ImGui::TextDisabled("click: fly there, inspect, select its movable nodes");
  for (const WorstElement& w : worst) {
    char label[96];
    std::snprintf(label, sizeof label, "%-7u q %7.4f  %d free  %s", w.element, w.quality,
                  w.free_nodes, verdict_name(w.verdict));
    if (ImGui::Selectable(label, doc.view.inspected == size_t(w.element)))
      out.push_back(cmd_n(CommandKind::Focus, long(w.element)));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", w.message.c_str());
  }
}

void inspector_panel(const Document& doc, UiState&, std::vector<Command>& out) {
  if (!doc.view.inspected || *doc.view.inspected >= doc.mesh().num_elements()) return;
  constexpr float kWidth = 330;
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - kWidth - 8, 8), ImGuiCond_Always);
  // A fixed size: an auto-sized window is hidden on its first frame (a screenshot straight
  // after `inspect` would miss it).
  ImGui::SetNextWindowSize(ImVec2(kWidth, 320));
  bool open = true;
  if (!ImGui::Begin(
          "SSO inspector", &open,
          ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  if (!open) out.push_back(cmd_n(CommandKind::Inspect, -1));
  const InspectedElement inspected = inspect_element(doc, *doc.view.inspected);
  const ElementDeformation& d = inspected.deformation;
  // What limits it (core/passes/explain.h): fixed nodes, a single free node at its ceiling.
  if (!doc.inspected_explanation().empty())
    ImGui::TextWrapped("%s", doc.inspected_explanation().c_str());
  else if (doc.busy())
    ImGui::TextDisabled("explained once the cycles end");
  ImGui::TextWrapped("element %zu (%zu nodes), sigma %.2f%s", inspected.element, d.corners.size(),
                     inspected.sigma, doc.mesh().dim == 3 ? ", in its own plane" : "");
  ImGui::Text("lambda %.4g   k %.4f", d.factors.lambda, d.factors.k);
  ImGui::Text("q before %.4f  ->  after %.4f", d.factors.q_before, d.factors.q_after);
  const float w = ImGui::GetContentRegionAvail().x, h = 170;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(w, h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p, ImVec2(p.x + w, p.y + h), IM_COL32(25, 25, 28, 255));
  double lx = 1e300, ly = 1e300, hx = -1e300, hy = -1e300;
  for (const auto* poly : {&d.corners, &d.stretched, &d.shrunk})
    for (Vec2 q : *poly) {
      lx = std::min(lx, q.x);
      hx = std::max(hx, q.x);
      ly = std::min(ly, q.y);
      hy = std::max(hy, q.y);
    }
  const double s = 0.9 * std::min(w / std::max(hx - lx, 1e-300), h / std::max(hy - ly, 1e-300));
  auto map = [&](Vec2 q) {
    return ImVec2(p.x + w / 2 + float((q.x - 0.5 * (lx + hx)) * s),
                  p.y + h / 2 - float((q.y - 0.5 * (ly + hy)) * s));
  };
  auto polygon = [&](const std::vector<Vec2>& poly, ImU32 colour, float width) {
    for (size_t k = 0; k < poly.size(); ++k)
      dl->AddLine(map(poly[k]), map(poly[(k + 1) % poly.size()]), colour, width);
  };
  // The paper's Figures 1-2: input, stretched (eq. 3-4), shrunk about the centroid (eq. 5-6).
  polygon(d.corners, IM_COL32(235, 235, 235, 255), 2.0f);
  polygon(d.stretched, IM_COL32(255, 150, 40, 255), 1.5f);
  polygon(d.shrunk, IM_COL32(0, 220, 255, 255), 2.0f);
  for (size_t k = 0; k < d.corners.size() && k < d.stretched.size(); ++k)
    dl->AddLine(map(d.corners[k]), map(d.stretched[k]), IM_COL32(255, 150, 40, 120));
  dl->AddCircleFilled(map(d.centroid_before), 3, IM_COL32(255, 255, 255, 255));
  ImGui::TextColored(ImVec4(0.92f, 0.92f, 0.92f, 1), "before");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(1, 0.6f, 0.15f, 1), "stretched");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(0, 0.86f, 1, 1), "shrunk (result)");
  ImGui::End();
}

}  // namespace meshsmooth::studio
