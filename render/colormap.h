// Colour maps for scalar quantities (element quality): a table of evenly spaced RGB stops,
// interpolated linearly. GL-free so that the histogram, the colour bar and tests share it.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace meshsmooth::render {

enum class ColorMapId { Viridis, Turbo, Coolwarm, Grayscale };

struct Rgb {
  float r = 0, g = 0, b = 0;  ///< each in [0, 1]
};

/// Colour of invalid elements (quality <= 0): magenta, a colour none of the maps contains.
constexpr Rgb kInvalidColor{1.0f, 0.0f, 1.0f};

const char* colormap_name(ColorMapId id);  ///< "viridis", "turbo", "coolwarm", "grayscale"
std::optional<ColorMapId> parse_colormap(const std::string& name);
const std::vector<ColorMapId>& all_colormaps();

/// The map's stops, evenly spaced over [0, 1].
const std::vector<Rgb>& colormap_stops(ColorMapId id);

/// Colour at t in [0, 1] (clamped), linear between stops; `reversed` reads the map from 1 to 0.
Rgb colormap_at(ColorMapId id, double t, bool reversed = false);

/// How quality values are mapped to t = (q - lo) / (hi - lo).
struct ColorRange {
  /// Unit by default: a fixed scale reads the same on every mesh (a percentile range painted a
  /// good mesh's q = 0.83 as a defect). Auto: the robust range of the data.
  enum class Mode { Auto, Unit, Fixed } mode = Mode::Unit;
  double lo = 0, hi = 1;  ///< used by Fixed (and filled by Auto)
};

/// Robust range of the valid (> 0, finite) values: the 1st and 99th percentiles, so that a few
/// outliers do not wash out the map. Falls back to [0, 1] without valid values and widens a
/// degenerate range. Cost O(n) (nth_element), memory O(n).
std::array<double, 2> robust_range(const std::vector<double>& values);

/// Resolves `range` for `values`: Unit gives [0, 1], Fixed its own lo/hi, Auto robust_range().
std::array<double, 2> resolve_range(const ColorRange& range, const std::vector<double>& values);

/// The colour a value is drawn with: kInvalidColor for q <= 0 or NaN, else the map at the
/// normalised value.
Rgb quality_color(ColorMapId id, bool reversed, std::array<double, 2> range, double q);

}  // namespace meshsmooth::render
