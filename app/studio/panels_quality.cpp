// Panels about quality: smoothing controls, the histogram with range selection, statistics with
// the convergence plot, and the SSO inspector.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/ui_state.h"
#include "core/planar/sso.h"

namespace ms::studio {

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

}  // namespace

void refresh_quality_views(const Document& doc, UiState& ui) {
  if (!doc.has_mesh()) return;
  if (ui.cached_quality_rev == doc.revisions().quality && ui.cached_mesh == &doc.mesh()) return;
  ui.cached_quality_rev = doc.revisions().quality;
  ui.cached_mesh = &doc.mesh();
  ui.stats = quality_stats(doc.mesh(), doc.quality());
  ui.histogram.assign(kHistogramBins, 0);
  ui.histogram_invalid = 0;
  for (double q : doc.quality()) {
    if (!(q > 0)) {
      ++ui.histogram_invalid;
      continue;
    }
    int b = std::min(kHistogramBins - 1, int(q * kHistogramBins));
    ++ui.histogram[size_t(b)];
  }
}

void smoothing_panel(const Document& doc, UiState&, std::vector<Command>& out) {
  if (!ImGui::CollapsingHeader("Smoothing", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const SmoothOptions& o = doc.smooth_options();
  const SmoothMethod methods[] = {SmoothMethod::Sso, SmoothMethod::Getme,
                                  SmoothMethod::SmartLaplace, SmoothMethod::Laplace};
  if (ImGui::BeginCombo("Method", method_name(o.method))) {
    for (SmoothMethod m : methods)
      if (ImGui::Selectable(method_name(m), m == o.method))
        out.push_back(cmd(CommandKind::SetMethod, method_name(m)));
    ImGui::EndCombo();
  }
  const Metric metrics[] = {Metric::Auto, Metric::RadiusRatio, Metric::MeanRatio,
                            Metric::ScaledJacobian, Metric::MinAngle};
  if (ImGui::BeginCombo("Metric", metric_name(doc.metric()))) {
    for (Metric m : metrics)
      if (ImGui::Selectable(metric_name(m), m == doc.metric()))
        out.push_back(cmd(CommandKind::SetMetric, metric_name(m)));
    ImGui::EndCombo();
  }
  if (o.method == SmoothMethod::Sso) {
    int variant = o.sso.variant == SsoVariant::Paper;
    const char* variants[] = {"default (guard, finish)", "paper (eq. 3-7 only)"};
    if (ImGui::Combo("Variant", &variant, variants, 2))
      out.push_back(cmd(CommandKind::SetVariant, variant ? "paper" : "default"));
    // 0 means "the variant's default" in the engine; the slider shows the value in effect.
    float sigma = float(effective_options(o).sso.stretch);
    if (ImGui::SliderFloat("Stretch sigma", &sigma, 0.05f, 3.0f, "%.2f")) {
      Command c = cmd(CommandKind::SetStretch);
      c.a = sigma;
      out.push_back(c);
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "eq. 4: lambda = sigma (1 - q) mean edge length; applies from the next "
          "cycle");
  }
  int boundary = o.boundary.mode == BoundaryMode::Slide;
  const char* boundaries[] = {"fixed", "slide"};
  if (ImGui::Combo("Boundary", &boundary, boundaries, 2))
    out.push_back(cmd(CommandKind::SetBoundary, boundaries[boundary]));
  bool guard = o.guard.enabled;
  if (ImGui::Checkbox("Validity guard", &guard)) out.push_back(cmd_n(CommandKind::SetGuard, guard));
  ImGui::SameLine();
  if (ImGui::Button("Worst-element pass")) out.push_back(cmd(CommandKind::Finish));
  if (doc.mesh().dim == 3) {
    // Surface options (SSO-QEM, core/surface/sso_surface.h); the paper variant ignores all three.
    bool project = o.surface.project;
    if (ImGui::Checkbox("Project onto loaded surface", &project))
      out.push_back(cmd_n(CommandKind::SetProject, project));
    float angle = float(o.surface.feature_angle_deg);
    if (ImGui::SliderFloat("Feature angle", &angle, 0.0f, 180.0f, "%.0f deg")) {
      Command c = cmd(CommandKind::SetFeatureAngle);
      c.a = angle;
      out.push_back(c);
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("edges whose dihedral angle exceeds this are feature lines: their nodes "
                        "slide along them; 180 = none");
    float deviation = float(o.surface.max_deviation);
    if (ImGui::SliderFloat("Max deviation", &deviation, 0.0f, 0.2f, "%.3f")) {
      Command c = cmd(CommandKind::SetMaxDeviation);
      c.a = deviation;
      out.push_back(c);
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("geometric guard: a node moves at most this far (mean edge lengths) from "
                        "the loaded surface; 0 = off");
  }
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
  ImGui::TextWrapped("cycles on: %s",
                     doc.cycle_device().empty() ? "(decided at the first cycle)"
                                                : doc.cycle_device().c_str());
  if (doc.busy()) {
    auto [done, total] = doc.job_progress();
    char label[64];
    std::snprintf(label, sizeof label, "%d / %d cycles", done, total);
    ImGui::ProgressBar(total ? float(done) / float(total) : 0.0f, ImVec2(-70, 0), label);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) out.push_back(cmd(CommandKind::Cancel));
  }
}

void histogram_panel(const Document& doc, UiState& ui, std::vector<Command>& out) {
  if (!ImGui::CollapsingHeader("Histogram", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Checkbox("log counts", &ui.histogram_log);
  ImGui::SameLine();
  ImGui::TextDisabled("drag to select a quality range");
  const float w = ImGui::GetContentRegionAvail().x, h = 110;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("hist", ImVec2(w, h));
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p, ImVec2(p.x + w, p.y + h), IM_COL32(25, 25, 28, 255));
  // The invalid elements get their own bar at the left, in the invalid colour.
  const float inv_w = 12, gap = 4, x0 = p.x + inv_w + gap, bw = (w - inv_w - gap) / kHistogramBins;
  size_t peak = std::max<size_t>(1, ui.histogram_invalid);
  for (size_t c : ui.histogram) peak = std::max(peak, c);
  auto height = [&](size_t c) {
    if (c == 0) return 0.0f;
    double f = ui.histogram_log ? std::log1p(double(c)) / std::log1p(double(peak))
                                : double(c) / double(peak);
    return float(f * (h - 4));
  };
  const auto range = doc.color_range();
  const auto& hl = doc.highlight;
  for (int b = 0; b < kHistogramBins; ++b) {
    const double lo = double(b) / kHistogramBins, hi = double(b + 1) / kHistogramBins;
    const bool lit = !hl || (hi > (*hl)[0] && lo < (*hl)[1]);
    render::Rgb c =
        render::quality_color(doc.view.colormap, doc.view.reversed, range, 0.5 * (lo + hi));
    float bh = height(ui.histogram[size_t(b)]);
    dl->AddRectFilled(ImVec2(x0 + b * bw, p.y + h - bh), ImVec2(x0 + (b + 1) * bw - 1, p.y + h),
                      to_imgui(c, lit ? 255 : 70));
  }
  dl->AddRectFilled(ImVec2(p.x, p.y + h - height(ui.histogram_invalid)),
                    ImVec2(p.x + inv_w, p.y + h), to_imgui(render::kInvalidColor));
  auto q_at = [&](float x) { return std::clamp(double(x - x0) / (w - inv_w - gap), 0.0, 1.0); };
  const ImVec2 m = ImGui::GetIO().MousePos;
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) ui.histogram_drag_start = q_at(m.x);
  if (ui.histogram_drag_start) {
    double a = *ui.histogram_drag_start, b = q_at(m.x);
    float xa = x0 + float(std::min(a, b)) * (w - inv_w - gap);
    float xb = x0 + float(std::max(a, b)) * (w - inv_w - gap);
    dl->AddRectFilled(ImVec2(xa, p.y), ImVec2(xb, p.y + h), IM_COL32(255, 255, 255, 50));
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
      Command c = cmd(CommandKind::SelectRange);
      // Snap to whole bins so the selection is what the bars show.
      c.a = std::floor(std::min(a, b) * kHistogramBins) / kHistogramBins;
      c.b = std::ceil(std::max(a, b) * kHistogramBins) / kHistogramBins;
      if (c.b <= c.a) c.b = c.a + 1.0 / kHistogramBins;
      out.push_back(c);
      ui.histogram_drag_start.reset();
    }
  } else if (hovered) {
    if (m.x < x0) {
      ImGui::SetTooltip("invalid (q <= 0): %zu elements", ui.histogram_invalid);
    } else {
      int b = std::min(kHistogramBins - 1, int(q_at(m.x) * kHistogramBins));
      ImGui::SetTooltip("quality [%.3f, %.3f): %zu elements", double(b) / kHistogramBins,
                        double(b + 1) / kHistogramBins, ui.histogram[size_t(b)]);
    }
  }
  if (hl) {
    ImGui::Text("selected [%.3f, %.3f], %zu nodes", (*hl)[0], (*hl)[1], doc.num_selected());
    if (ImGui::Button("Pin these nodes")) out.push_back(cmd(CommandKind::PinSelection));
    ImGui::SameLine();
    if (ImGui::Button("Clear range")) out.push_back(cmd(CommandKind::ClearSelection));
  }
}

void statistics_panel(const Document& doc, UiState& ui, std::vector<Command>& out) {
  if (!ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const QualityStats& s = ui.stats;
  ImGui::Text("%zu nodes, %zu elements, metric %s", doc.mesh().num_nodes(),
              doc.mesh().num_elements(), metric_name(doc.metric()));
  if (ImGui::BeginTable("stats", 6, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) {
    for (const char* h : {"n", "count", "mean", "min", "max", "invalid"})
      ImGui::TableSetupColumn(h);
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

  const auto& conv = doc.convergence();
  if (doc.measures_geometric_error()) {
    const ConvergencePoint* now = nullptr;
    for (const ConvergencePoint& c : conv)
      if (c.cycle == doc.cycle() && c.geometric_error >= 0) now = &c;
    if (now)
      ImGui::Text("geometric error %.4f", now->geometric_error);
    else
      ImGui::TextDisabled("geometric error: not measured at this cycle");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("two-sided Hausdorff distance to the surface as loaded / its mean edge "
                        "length, measured after every cycle");
    ImGui::TextDisabled("  coarse: sampled at %.2f edge (compare: 0.05)",
                        doc.geometric_error_spacing_fraction());
  }
  // Convergence: mean (white) and min (orange) quality against cycle, and for surfaces the
  // geometric error (cyan, its own scale); click to jump there.
  if (conv.size() < 2) {
    ImGui::TextDisabled("convergence plot after the first cycle");
    return;
  }
  const float w = ImGui::GetContentRegionAvail().x, h = 90;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("conv", ImVec2(w, h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p, ImVec2(p.x + w, p.y + h), IM_COL32(25, 25, 28, 255));
  double lo = 1, hi = 0;
  for (const ConvergencePoint& c : conv) {
    lo = std::min(lo, std::max(c.min, -1.0));
    hi = std::max(hi, c.mean);
  }
  hi = std::min(1.0, hi + 0.02);
  lo = std::max(-1.0, lo - 0.02);
  const double last = double(conv.back().cycle);
  auto pt = [&](long cycle, double q) {
    return ImVec2(p.x + 4 + float(cycle / std::max(1.0, last)) * (w - 8),
                  p.y + h - 4 - float((q - lo) / (hi - lo)) * (h - 8));
  };
  for (size_t i = 1; i < conv.size(); ++i) {
    dl->AddLine(pt(conv[i - 1].cycle, conv[i - 1].mean), pt(conv[i].cycle, conv[i].mean),
                IM_COL32(240, 240, 240, 255), 1.5f);
    dl->AddLine(pt(conv[i - 1].cycle, conv[i - 1].min), pt(conv[i].cycle, conv[i].min),
                IM_COL32(255, 150, 40, 255), 1.5f);
  }
  double error_max = 0;
  for (const ConvergencePoint& c : conv) error_max = std::max(error_max, c.geometric_error);
  const bool plot_error = doc.measures_geometric_error() && error_max > 0;
  auto error_pt = [&](long cycle, double g) {
    return ImVec2(p.x + 4 + float(cycle / std::max(1.0, last)) * (w - 8),
                  p.y + h - 4 - float(g / (1.1 * error_max)) * (h - 8));
  };
  if (plot_error)
    for (size_t i = 1; i < conv.size(); ++i)
      if (conv[i - 1].geometric_error >= 0 && conv[i].geometric_error >= 0)
        dl->AddLine(error_pt(conv[i - 1].cycle, conv[i - 1].geometric_error),
                    error_pt(conv[i].cycle, conv[i].geometric_error), IM_COL32(80, 200, 255, 255),
                    1.5f);
  const ImVec2 now = pt(doc.cycle(), hi);
  dl->AddLine(ImVec2(now.x, p.y), ImVec2(now.x, p.y + h), IM_COL32(0, 220, 255, 160));
  if (ImGui::IsItemHovered()) {
    const float mx = ImGui::GetIO().MousePos.x;
    long cycle = std::lround((mx - p.x - 4) / (w - 8) * last);
    cycle = std::clamp(cycle, 0L, long(last));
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
  ImGui::TextColored(ImVec4(0.95f, 0.95f, 0.95f, 1), "mean");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(1, 0.6f, 0.15f, 1), "min");
  ImGui::SameLine();
  if (plot_error) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.31f, 0.78f, 1, 1), "geom. error (0..%.3f)", 1.1 * error_max);
  }
  ImGui::TextDisabled("quality %.2f .. %.2f over %ld cycles", lo, hi, long(last));
}

void inspector_panel(const Document& doc, UiState&) {
  if (!doc.inspected || *doc.inspected >= doc.mesh().num_elements()) return;
  if (!ImGui::CollapsingHeader("SSO inspector", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const Mesh& mesh = doc.mesh();
  const size_t e = *doc.inspected;
  std::vector<Vec2> corners;
  for (int k = 0; k < mesh.element_size(e); ++k)
    corners.push_back(xy(mesh.points[mesh.element(e)[k]]));
  const SmoothOptions& o = doc.smooth_options();
  const Metric lambda_metric =
      o.sso.lambda_metric == Metric::Auto ? doc.metric() : o.sso.lambda_metric;
  const double sigma = effective_options(o).sso.stretch;
  ElementDeformation d = deform_element(corners, doc.metric(), sigma, lambda_metric);
  ImGui::Text("element %zu (%zu nodes), sigma %.2f", e, corners.size(), sigma);
  ImGui::Text("lambda %.4g   k %.4f", d.factors.lambda, d.factors.k);
  ImGui::Text("q before %.4f  ->  after %.4f", d.factors.q_before, d.factors.q_after);
  const float w = ImGui::GetContentRegionAvail().x, h = 200;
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
}

}  // namespace ms::studio
