// libFuzzer target for the editor's script parser (app/studio/script.h): each input line parsed as
// a script line. Anything but std::invalid_argument or MeshError for a bad line is a bug, and so is
// a parsed command whose script text (the session recorder's) does not parse back to the same text.
// The command path it reaches (the studio logic library, without GL):
// fuzz-sources: app/studio/script.cpp app/studio/commands.cpp app/studio/document.cpp
// fuzz-sources: app/studio/histogram.cpp app/studio/history.cpp app/studio/inspector.cpp
// fuzz-sources: app/studio/recorder.cpp app/studio/job_runner.cpp app/studio/method_comparison.cpp
// fuzz-sources: app/studio/picking.cpp app/studio/settings.cpp app/studio/camera3d.cpp
// fuzz-sources: app/studio/geometric_error.cpp app/cli/json_report.cpp render/colormap.cpp
// fuzz-sources: render/triangulate.cpp render/vertex_clustering.cpp render/view_culling.cpp
// fuzz-sources: render/progressive_schedule.cpp
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "app/studio/script.h"
#include "core/mesh/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string line;
  for (size_t i = 0; i <= size; ++i) {
    if (i < size && data[i] != '\n') {
      line += char(data[i]);
      continue;
    }
    try {
      const auto c = meshsmooth::studio::parse_script_line(line);
      if (c) {
        const auto text = meshsmooth::studio::script_text(*c);
        if (text) {
          const auto again = meshsmooth::studio::parse_script_line(*text);
          if (!again || meshsmooth::studio::script_text(*again) != text) std::abort();
        }
      }
    } catch (const std::invalid_argument&) {
    } catch (const meshsmooth::MeshError&) {
    }
    line.clear();
  }
  return 0;
}
