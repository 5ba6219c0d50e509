// meshsmooth-studio: the interactive mesh-quality editor, and its script mode for tests.
//
//   meshsmooth-studio [MESH]                  interactive
//   meshsmooth-studio --script FILE [MESH]    run FILE's commands in a real window, then exit
//   meshsmooth-studio --record FILE [MESH]    also write the session's commands to FILE
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "app/studio/script.h"
#include "app/studio/studio_app.h"
#include "core/io/atomic_file.h"
#include "core/mesh/error.h"

namespace {

void usage(FILE* out) {
  std::fprintf(out,
               "usage: meshsmooth-studio [--size WxH] [--timing] [--script FILE] [--record FILE] "
               "[MESH]\n"
               "  --timing       print frame, upload and cycle times at exit\n"
               "  --script FILE  run FILE's commands (one a line) in a window, then exit;\n"
               "                 exit 0 on success, 2 with FILE:LINE: message on the first error\n"
               "  --record FILE  write every command of the session to FILE as a script that\n"
               "                 --script replays (same state, same exported bytes)\n"
               "script commands:\n%s\n",
               meshsmooth::studio::script_usage().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  meshsmooth::studio::StudioOptions options;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    } else if (a == "--timing") {
      options.timing = true;
    } else if (a == "--script" && i + 1 < argc) {
      options.script_path = argv[++i];
    } else if (a == "--record" && i + 1 < argc) {
      options.record_path = argv[++i];
      try {
        meshsmooth::check_writable_target(options.record_path);  // a typo fails now, not at the end
      } catch (const meshsmooth::MeshError& e) {
        std::fprintf(stderr, "meshsmooth-studio: --record: %s\n", e.what());
        return 2;
      }
    } else if (a == "--size" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%dx%d", &options.width, &options.height) != 2 ||
          options.width < 64 || options.height < 64) {
        std::fprintf(stderr, "meshsmooth-studio: --size wants WxH, e.g. 1280x800\n");
        return 2;
      }
      options.size_given = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "meshsmooth-studio: unknown option %s\n", a.c_str());
      usage(stderr);
      return 2;
    } else if (options.mesh_path.empty()) {
      options.mesh_path = a;
    } else {
      std::fprintf(stderr, "meshsmooth-studio: one mesh at a time (got %s and %s)\n",
                   options.mesh_path.c_str(), a.c_str());
      return 2;
    }
  }
  if (!options.script_path.empty()) {
    try {
      options.script = meshsmooth::studio::read_script(options.script_path);
    } catch (const meshsmooth::MeshError& e) {
      std::fprintf(stderr, "meshsmooth-studio: %s\n", e.what());
      return 2;
    }
  }
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    std::fprintf(stderr,
                 "meshsmooth-studio: no display (DISPLAY is not set); run it under a desktop or "
                 "xvfb-run, or use the command-line tool: meshsmooth --help\n");
    return 1;
  }
  return meshsmooth::studio::run_studio(options);
}
