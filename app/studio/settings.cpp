#include "app/studio/settings.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.h"
#include "core/mesh/error.h"

namespace meshsmooth::studio {

std::string settings_path() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && *xdg) return std::string(xdg) + "/meshsmooth/studio.json";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::string(home) + "/.config/meshsmooth/studio.json";
  return "";
}

Settings load_settings(const std::string& path, std::string* warning) {
  Settings s;
  std::ifstream in(path);
  if (!in) return s;
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    if (auto id = render::parse_colormap(j.value("colormap", std::string("viridis"))))
      s.colormap = *id;
    s.reversed = j.value("reversed", s.reversed);
    s.show_panels = j.value("panels", s.show_panels);
    s.show_edges = j.value("edges", s.show_edges);
    const std::string nodes = j.value("nodes", std::string("marked"));
    s.nodes = nodes == "none"  ? NodeDisplay::None
              : nodes == "all" ? NodeDisplay::All
                               : NodeDisplay::Marked;
    s.width = std::clamp(j.value("width", s.width), 320, 16384);
    s.height = std::clamp(j.value("height", s.height), 240, 16384);
    for (const auto& f : j.value("recent_files", nlohmann::json::array()))
      if (f.is_string() && s.recent_files.size() < kMaxRecent)
        s.recent_files.push_back(f.get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    if (warning) *warning = path + ": settings ignored (" + e.what() + ")";
    return Settings{};
  }
  return s;
}

bool save_settings(const Settings& s, const std::string& path, std::string* error) {
  nlohmann::json j;
  j["colormap"] = render::colormap_name(s.colormap);
  j["reversed"] = s.reversed;
  j["panels"] = s.show_panels;
  j["edges"] = s.show_edges;
  j["nodes"] = s.nodes == NodeDisplay::None  ? "none"
               : s.nodes == NodeDisplay::All ? "all"
                                             : "marked";
  j["width"] = s.width;
  j["height"] = s.height;
  j["recent_files"] = s.recent_files;
  try {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    write_file_atomically(path, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
  return true;
}

void add_recent(std::vector<std::string>& recent, const std::string& path) {
  recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
  recent.insert(recent.begin(), path);
  if (recent.size() > kMaxRecent) recent.resize(kMaxRecent);
}

}  // namespace meshsmooth::studio
