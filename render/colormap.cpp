#include "render/colormap.h"

#include <algorithm>
#include <cmath>

namespace meshsmooth::render {

namespace {

// matplotlib's viridis (CC0, van der Walt & Smith) sampled at t = 0, 0.1, ..., 1.
const std::vector<Rgb> kViridis = {
    {0.267004f, 0.004874f, 0.329415f}, {0.282623f, 0.140926f, 0.457517f},
    {0.253935f, 0.265254f, 0.529983f}, {0.206756f, 0.371758f, 0.553117f},
    {0.163625f, 0.471133f, 0.558148f}, {0.127568f, 0.566949f, 0.550556f},
    {0.134692f, 0.658636f, 0.517649f}, {0.266941f, 0.748751f, 0.440573f},
    {0.477504f, 0.821444f, 0.318195f}, {0.741388f, 0.873449f, 0.149561f},
    {0.993248f, 0.906157f, 0.143936f}};

// Google's Turbo through Mikhailov's published degree-5 polynomial fit, sampled at 33 stops.
std::vector<Rgb> make_turbo() {
  auto poly = [](const double* c, double t) {
    return c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
  };
  const double r[] = {0.13572138,   4.61539260,    -42.66032258,
                      132.13108234, -152.94239396, 59.28637943};
  const double g[] = {0.09140261, 2.19418839, 4.84296658, -14.18503333, 4.27729857, 2.82956604};
  const double b[] = {0.10667330,   12.64194608,  -60.58204836,
                      110.36276771, -89.90310912, 27.34824973};
  std::vector<Rgb> stops;
  for (int i = 0; i <= 32; ++i) {
    double t = i / 32.0;
    auto c = [](double v) { return float(std::clamp(v, 0.0, 1.0)); };
    stops.push_back({c(poly(r, t)), c(poly(g, t)), c(poly(b, t))});
  }
  return stops;
}

// Moreland's diverging cool-warm: its two end colours and its neutral middle, interpolated in RGB
// (an approximation of his Msh-space interpolation that keeps the same ends and midpoint).
const std::vector<Rgb> kCoolwarm = {
    {0.230f, 0.299f, 0.754f}, {0.865f, 0.865f, 0.865f}, {0.706f, 0.016f, 0.150f}};

const std::vector<Rgb> kGrayscale = {{0, 0, 0}, {1, 1, 1}};

}  // namespace

const char* colormap_name(ColorMapId id) {
  switch (id) {
    case ColorMapId::Viridis:
      return "viridis";
    case ColorMapId::Turbo:
      return "turbo";
    case ColorMapId::Coolwarm:
      return "coolwarm";
    case ColorMapId::Grayscale:
      return "grayscale";
  }
  return "?";
}

const std::vector<ColorMapId>& all_colormaps() {
  static const std::vector<ColorMapId> ids = {ColorMapId::Viridis, ColorMapId::Turbo,
                                              ColorMapId::Coolwarm, ColorMapId::Grayscale};
  return ids;
}

std::optional<ColorMapId> parse_colormap(const std::string& name) {
  for (ColorMapId id : all_colormaps())
    if (name == colormap_name(id)) return id;
  return std::nullopt;
}

const std::vector<Rgb>& colormap_stops(ColorMapId id) {
  static const std::vector<Rgb> turbo = make_turbo();
  switch (id) {
    case ColorMapId::Viridis:
      return kViridis;
    case ColorMapId::Turbo:
      return turbo;
    case ColorMapId::Coolwarm:
      return kCoolwarm;
    case ColorMapId::Grayscale:
      return kGrayscale;
  }
  return kViridis;
}

Rgb colormap_at(ColorMapId id, double t, bool reversed) {
  const std::vector<Rgb>& stops = colormap_stops(id);
  if (!(t >= 0)) t = 0;  // also catches NaN
  t = std::min(t, 1.0);
  if (reversed) t = 1.0 - t;
  double s = t * double(stops.size() - 1);
  size_t i = std::min(size_t(s), stops.size() - 2);
  float f = float(s - double(i));
  const Rgb& a = stops[i];
  const Rgb& b = stops[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

std::array<double, 2> robust_range(const std::vector<double>& values) {
  std::vector<double> valid;
  valid.reserve(values.size());
  for (double q : values)
    if (q > 0 && std::isfinite(q)) valid.push_back(q);
  if (valid.empty()) return {0.0, 1.0};
  auto percentile = [&](double p) {
    size_t k = size_t(p * double(valid.size() - 1) + 0.5);
    std::nth_element(valid.begin(), valid.begin() + long(k), valid.end());
    return valid[k];
  };
  double lo = percentile(0.01);
  double hi = percentile(0.99);
  if (hi - lo < 1e-6) {  // one value (a regular mesh): centre a small window on it
    lo = std::max(0.0, lo - 0.05);
    hi = std::min(1.0, hi + 0.05);
    if (hi <= lo) hi = lo + 0.1;
  }
  return {lo, hi};
}

std::array<double, 2> resolve_range(const ColorRange& range, const std::vector<double>& values) {
  switch (range.mode) {
    case ColorRange::Mode::Unit:
      return {0.0, 1.0};
    case ColorRange::Mode::Fixed:
      return {range.lo, range.hi};
    case ColorRange::Mode::Auto:
      return robust_range(values);
  }
  return {0.0, 1.0};
}

Rgb quality_color(ColorMapId id, bool reversed, std::array<double, 2> range, double q) {
  if (!(q > 0)) return kInvalidColor;
  double span = range[1] - range[0];
  double t = span > 0 ? (q - range[0]) / span : 0.5;
  return colormap_at(id, t, reversed);
}

}  // namespace meshsmooth::render
