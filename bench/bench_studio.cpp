// Frame and cycle times of the editor (with a one-million-element mesh the editor must stay
// interactive: frame time and cycle time measured), in a real window with the editor's own
// renderer, offscreen frame cache and panels (Dear ImGui), run under xvfb-run by
// scripts/bench-studio (Mesa llvmpipe where there is no GPU). Every frame ends with glFinish()
// after the swap, so its wall time is the time until the pixels exist.
//
//   Editor/IdleFrame         nothing changed: the cached mesh picture is blitted, panels drawn
//   Editor/CameraFrame       the camera moved (a 3-pixel pan each frame): the coarse stand-in
//   Editor/FullRedraw        after a cycle: positions and quality re-uploaded, every layer drawn
//                            into the cache in one frame, blitted, panels drawn (the editor
//                            with `progressive off`)
//   Editor/ProgressiveRedraw the same picture as the editor draws it: re-upload, then the chunks
//                            a frame that fit the adaptive frame budget into a second
//                            framebuffer, the previous picture shown until it is complete; the
//                            time is until complete, counters longest_frame_ms (the first frame
//                            includes the re-upload), longest_later_frame_ms (the frames after
//                            it) and frames (per picture)
//   Editor/Cycle             one SSO cycle through the editor's path: Document step (undo
//                            snapshot, quality, convergence) and the re-upload
//   Editor/CoarseBuild       a camera frame right after the positions changed: it first
//                            rebuilds the coarse triangles (vertex clustering)
//   Baseline/SmootherCycle   the same cycle straight through the engine
//   (meshsmooth::Smoother::step) mesh:0 / mesh:1          a 10k / the 1M mixed mesh;
//   scripts/bench-studio reports each 1M
//                            figure with its ratio to the 10k frame, and the editor's cycle with
//                            its ratio to the engine's, all from the same run
//
// The 1M mesh is bench/bench_meshes' mixed_mesh_1m() (clipped Voronoi, triangles to octagons).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <benchmark/benchmark.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#include "app/studio/commands.h"
#include "app/studio/document.h"
#include "app/studio/ui_state.h"
#include "bench/bench_meshes.h"
#include "core/smoother/smoother.h"
#include "generate/generate.h"
#include "render/frame_cache.h"
#include "render/gl.h"
#include "render/mesh_renderer.h"
#include "render/progressive_redraw.h"

namespace meshsmooth::bench {
namespace {

using studio::Command;
using studio::CommandKind;
using studio::Document;

constexpr int kWidth = 1280, kHeight = 800;
constexpr float kSidebar = 360;  // the editor's default sidebar width
// The editor's threshold (app/studio/frame.h, FrameDrawer::kCoarseAbove): above it camera frames
// draw the coarse stand-in.
constexpr size_t kCoarseAbove = 400000;

GLFWwindow* window() {
  static GLFWwindow* w = [] {
    if (!glfwInit()) {
      std::fprintf(stderr, "bench_studio: no display (run under xvfb-run)\n");
      std::exit(1);
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* win = glfwCreateWindow(kWidth, kHeight, "bench_studio", nullptr, nullptr);
    if (!win) {
      std::fprintf(stderr, "bench_studio: cannot create an OpenGL 3.3 window\n");
      std::exit(1);
    }
    glfwMakeContextCurrent(win);
    glfwSwapInterval(0);
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(win, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    return win;
  }();
  return w;
}

// One editor state: document, renderer, frame cache, UI state.
struct Scene {
  Document doc;
  std::unique_ptr<render::MeshRenderer> renderer;
  // The complete picture and the one building up (swapped on completion), as in the editor.
  std::unique_ptr<render::FrameCache> cache = std::make_unique<render::FrameCache>();
  std::unique_ptr<render::FrameCache> building = std::make_unique<render::FrameCache>();
  render::FrameCache coarse;
  render::ProgressiveRedraw progressive;
  double redraws = 0;  ///< in the progressive frames' key: each pass is a new picture
  studio::UiState ui;
  std::vector<double> camera_key_drawn;
};

const Mesh& mixed_10k() {
  static const Mesh mesh = [] {
    MixedOptions m;
    m.target_elements = 10000;
    m.target_mean = 0.6;
    return generate_mixed(m).mesh;
  }();
  return mesh;
}

Scene& scene(int which) {
  static std::map<int, std::unique_ptr<Scene>> scenes;
  auto& s = scenes[which];
  if (!s) {
    window();
    s = std::make_unique<Scene>();
    s->doc.load(which == 1 ? mixed_mesh_1m() : mixed_10k(), which == 1 ? "mixed-1m" : "mixed-10k");
    s->renderer = std::make_unique<render::MeshRenderer>();
    s->renderer->set_mesh(s->doc.mesh());
    s->renderer->set_ghost_points(s->doc.original_points());
    s->renderer->update_quality(s->doc.quality());
    s->renderer->update_node_flags(s->doc.node_flags());
    auto b = studio::mesh_bounds(s->doc.mesh());
    s->doc.view.camera.fit(b[0], b[1], studio::Viewport{kWidth - kSidebar, double(kHeight)});
  }
  return *s;
}

render::ViewTransform view_of(const Document& doc) {
  render::ViewTransform v;
  v.x = int(kSidebar);
  v.width = kWidth - int(kSidebar);
  v.height = kHeight;
  v.center_x = doc.view.camera.center.x;
  v.center_y = doc.view.camera.center.y;
  v.scale = doc.view.camera.scale;
  return v;
}

render::DrawStyle style_of(const Document& doc) {
  render::DrawStyle style;
  style.colormap = doc.view.colormap;
  style.range = doc.color_range();
  style.edges = doc.view.show_edges && doc.mean_edge() * doc.view.camera.scale >= 3.0;
  style.nodes = int(doc.view.nodes);
  return style;
}

// Starts the panels' frame (the editor draws them every frame).
void begin_panels(Scene& s) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  std::vector<Command> ignored;
  studio::draw_panels(s.doc, s.ui, ignored);
  ImGui::Render();
}

enum class Frame { Idle, Camera, Full };

// One editor frame, as the editor draws it (frame.cpp): the panels, then the mesh layers (from the
// cache, coarse, or in full into the cache), the panels over them, swap, glFinish.
// MESHSMOOTH_BENCH_SHOTS=DIR: the first frame of each kind and mesh is also written as a PNG
// there, to look at what was timed.
void frame(Scene& s, Frame kind) {
  begin_panels(s);
  const render::ViewTransform v = view_of(s.doc);
  const render::DrawStyle style = style_of(s.doc);
  const std::vector<double> key{v.center_x, v.center_y, v.scale, double(s.doc.revisions().points)};
  glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
  if (kind == Frame::Idle && s.cache->holds(key, kWidth, kHeight)) {
    s.cache->blit();
  } else if (kind == Frame::Camera && s.renderer->visible_triangles(v) > kCoarseAbove) {
    // As the editor: at half the resolution, stretched to the window.
    s.coarse.begin({}, kWidth / 2, kHeight / 2);
    glViewport(0, 0, kWidth / 2, kHeight / 2);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    s.renderer->draw_coarse(render::scaled(v, 0.5), style);
    s.coarse.end();
    s.coarse.blit_scaled(kWidth, kHeight);
    s.cache->invalidate();
  } else {
    s.cache->begin(key, kWidth, kHeight);
    glViewport(0, 0, kWidth, kHeight);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    s.renderer->draw(v, style);
    s.cache->end();
    s.cache->blit();
  }
  glViewport(0, 0, kWidth, kHeight);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  static std::map<std::pair<const Scene*, int>, bool> shot;
  if (const char* dir = std::getenv("MESHSMOOTH_BENCH_SHOTS"); dir && !shot[{&s, int(kind)}]) {
    shot[{&s, int(kind)}] = true;
    const char* names[] = {"idle", "camera", "full"};
    render::save_framebuffer_png(kWidth, kHeight,
                                 std::string(dir) + "/" + names[int(kind)] + "-" +
                                     std::to_string(s.doc.mesh().num_elements()) + ".png",
                                 nullptr);
  }
  glfwSwapBuffers(window());
  glFinish();
  glfwPollEvents();
}

// One frame of the editor's progressive full redraw (frame.cpp FrameDrawer::draw): the next
// chunks that fit the frame budget into the building framebuffer, and the previous picture (the
// camera did not move) until it is complete; panels, swap, glFinish. `spent_ms`: the re-upload's
// time in this frame, off the budget. True when complete.
bool progressive_frame(Scene& s, double spent_ms) {
  begin_panels(s);
  const render::ViewTransform v = view_of(s.doc);
  const std::vector<double> key{v.center_x, v.center_y, v.scale, s.redraws};
  glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
  const render::ProgressiveStep step = s.progressive.advance(
      *s.building, key, kWidth, kHeight, {{s.renderer.get(), v, style_of(s.doc)}}, 0, spent_ms);
  if (step.complete) std::swap(s.cache, s.building);
  s.cache->blit();
  glViewport(0, 0, kWidth, kHeight);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glfwSwapBuffers(window());
  glFinish();
  glfwPollEvents();
  return step.complete;
}

// The re-upload after positions changed (frame.cpp FrameDrawer::sync).
void reupload(Scene& s) {
  s.renderer->update_points(s.doc.mesh());
  s.renderer->update_quality(s.doc.quality());
  s.renderer->update_node_flags(s.doc.node_flags());
  glFinish();
}

void BM_IdleFrame(benchmark::State& state) {
  Scene& s = scene(int(state.range(0)));
  frame(s, Frame::Full);  // fill the cache
  for (auto _ : state) frame(s, Frame::Idle);
}

void BM_CameraFrame(benchmark::State& state) {
  Scene& s = scene(int(state.range(0)));
  frame(s, Frame::Camera);  // builds the coarse triangles once (not timed)
  int i = 0;
  for (auto _ : state) {
    s.doc.view.camera.pan((i++ & 1) ? 3 : -3, 0);
    frame(s, Frame::Camera);
  }
  state.counters["coarse_triangles"] = double(s.renderer->num_coarse_triangles());
  state.counters["triangles"] = double(s.renderer->num_triangles());
}

void BM_CoarseBuild(benchmark::State& state) {
  Scene& s = scene(int(state.range(0)));
  for (auto _ : state) {
    s.renderer->update_points(s.doc.mesh());  // invalidates the coarse triangles
    frame(s, Frame::Camera);
  }
}

void BM_FullRedraw(benchmark::State& state) {
  Scene& s = scene(int(state.range(0)));
  for (auto _ : state) {
    reupload(s);
    frame(s, Frame::Full);
  }
}

void BM_ProgressiveRedraw(benchmark::State& state) {
  using clock = std::chrono::steady_clock;
  Scene& s = scene(int(state.range(0)));
  frame(s, Frame::Full);  // the previous picture, shown while the new one builds up
  double longest = 0, longest_later = 0, frames = 0, passes = 0;
  for (auto _ : state) {
    auto start = clock::now();
    reupload(s);  // after a cycle
    double upload_ms = std::chrono::duration<double, std::milli>(clock::now() - start).count();
    s.redraws += 1;
    for (bool complete = false; !complete; upload_ms = 0) {
      const bool first = upload_ms > 0;
      complete = progressive_frame(s, upload_ms);
      const auto end = clock::now();
      const double ms = std::chrono::duration<double, std::milli>(end - start).count();
      longest = std::max(longest, ms);
      if (!first) longest_later = std::max(longest_later, ms);
      start = end;
      ++frames;
    }
    ++passes;
  }
  state.counters["longest_frame_ms"] = longest;
  state.counters["longest_later_frame_ms"] = longest_later;  // the frames after the re-upload
  state.counters["frames"] = frames / std::max(1.0, passes);
  state.counters["chunks_per_frame"] = double(s.progressive.budget().chunks());
}

void BM_Cycle(benchmark::State& state) {
  Scene& s = scene(int(state.range(0)));
  Command step;
  step.kind = CommandKind::Step;
  step.n = 1;
  for (auto _ : state) {
    studio::apply(s.doc, step);
    reupload(s);
  }
}

void BM_SmootherCycle(benchmark::State& state) {
  SmoothOptions o;
  o.keep_history = false;
  Smoother smoother(state.range(0) == 1 ? mixed_mesh_1m() : mixed_10k(), o);
  for (auto _ : state) benchmark::DoNotOptimize(smoother.step());
}

#define FRAME_ARGS ArgName("mesh")->Arg(0)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond)
BENCHMARK(BM_IdleFrame)->Name("Editor/IdleFrame")->FRAME_ARGS->Iterations(40);
BENCHMARK(BM_CameraFrame)->Name("Editor/CameraFrame")->FRAME_ARGS->Iterations(30);
BENCHMARK(BM_CoarseBuild)->Name("Editor/CoarseBuild")->FRAME_ARGS->Iterations(3);
BENCHMARK(BM_FullRedraw)->Name("Editor/FullRedraw")->FRAME_ARGS->Iterations(5);
BENCHMARK(BM_ProgressiveRedraw)->Name("Editor/ProgressiveRedraw")->FRAME_ARGS->Iterations(5);
BENCHMARK(BM_SmootherCycle)->Name("Baseline/SmootherCycle")->FRAME_ARGS->Iterations(3);
BENCHMARK(BM_Cycle)->Name("Editor/Cycle")->FRAME_ARGS->Iterations(3);

}  // namespace
}  // namespace meshsmooth::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  meshsmooth::bench::window();  // the GL context, so that the report names the renderer
  benchmark::AddCustomContext("gl_renderer",
                              reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
