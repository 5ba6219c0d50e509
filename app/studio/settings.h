// Editor settings kept between runs (colour map, panels, window size, recent files) in a small
// JSON file: $XDG_CONFIG_HOME/meshsmooth/studio.json, else ~/.config/meshsmooth/studio.json.
// Script runs neither read nor write it, so tests do not depend on a user's settings.
#pragma once
#include <string>
#include <vector>

#include "app/studio/document.h"

namespace meshsmooth::studio {

struct Settings {
  render::ColorMapId colormap = render::ColorMapId::Viridis;
  bool reversed = false;
  bool show_panels = true;
  bool show_edges = true;
  NodeDisplay nodes = NodeDisplay::Marked;
  int width = 1280, height = 800;
  std::vector<std::string> recent_files;  ///< most recent first, at most kMaxRecent
};

constexpr size_t kMaxRecent = 10;

/// The settings file's path; empty when neither XDG_CONFIG_HOME nor HOME is set.
std::string settings_path();

/// Reads settings; a missing file gives the defaults, a malformed one the defaults and a
/// message in `warning` (never an exception).
Settings load_settings(const std::string& path, std::string* warning);

/// Writes settings atomically, creating the folder. Returns false with a message on failure.
bool save_settings(const Settings& settings, const std::string& path, std::string* error);

/// Moves `path` to the front of the recent list (no duplicates, at most kMaxRecent).
void add_recent(std::vector<std::string>& recent, const std::string& path);

}  // namespace meshsmooth::studio
