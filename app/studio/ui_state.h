// Transient UI state that is not the user's work: text being typed, drags in progress, the help
// overlay. Panels read the Document and this, and emit Commands.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "app/studio/commands.h"
#include "app/studio/histogram.h"
#include "core/quality/stats.h"

namespace meshsmooth::studio {

struct UiState {
  char open_path[1024] = "";
  char export_path[1024] = "";
  std::string export_for;  ///< the mesh path export_path was suggested for
  char screenshot_path[1024] = "screenshot.png";
  std::vector<std::string> recent_files;
  /// File > Record: the path typed; a click asks the window to start (record_request) or stop
  /// (record_stop) recording; `recording` is the window's answer, the file being written.
  char record_path[1024] = "session.txt";
  std::optional<std::string> record_request;
  bool record_stop = false;
  std::string recording;
  bool show_help = false;
  std::optional<double> histogram_drag_start;
  float sidebar_width = 360;
  uint64_t comparison_seen = 0;  ///< the comparison the window last opened for
  bool comparison_open = false;  ///< the methods' window is shown (its close button hides it)
  /// The list of worst elements was open last frame: the window keeps it up to date.
  bool worst_open = false;
  // Derived views of the document's quality, recomputed when its quality revision changes.
  uint64_t cached_quality_rev = ~uint64_t(0);
  const Mesh* cached_mesh = nullptr;
  bool cached_fit_to_data = false;
  QualityStats stats;
  QualityHistogram histogram;  ///< kHistogramBins bins (view.histogram_fit_to_data)
};

constexpr int kHistogramBins = 40;
constexpr size_t kWorstListed = 10;  ///< elements in the list of worst elements

void smoothing_panel(const Document& doc, UiState& ui, std::vector<Command>& out);
void histogram_panel(const Document& doc, UiState& ui, std::vector<Command>& out);
void statistics_panel(const Document& doc, UiState& ui, std::vector<Command>& out);
/// Methods side by side: a window over the view with the comparison's histograms overlaid, its
/// table and "keep"; it opens when a new comparison arrives.
void comparison_panel(const Document& doc, UiState& ui, std::vector<Command>& out);
/// The k worst elements with what limits each; a click flies there (the Focus command).
void worst_panel(const Document& doc, UiState& ui, std::vector<Command>& out);
/// The SSO inspector: a window at the top right of the view, while an element is inspected.
void inspector_panel(const Document& doc, UiState& ui, std::vector<Command>& out);
/// Recomputes the cached statistics and histogram if the document's quality changed.
void refresh_quality_views(const Document& doc, UiState& ui);

/// Draws the sidebar panels for `doc`, appending the user's actions to `out`.
void draw_panels(const Document& doc, UiState& ui, std::vector<Command>& out);

/// A colour bar of the document's colour map and range, `width` x `height` pixels, at the cursor.
void draw_color_bar(const Document& doc, float width, float height);

}  // namespace meshsmooth::studio
