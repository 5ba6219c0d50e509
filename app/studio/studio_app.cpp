#include "app/studio/studio_app.h"

// GL comes from render/gl.h (libepoxy) only; GLFW must not include a system GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <memory>

#include "app/studio/commands.h"
#include "app/studio/dialogs.h"
#include "app/studio/document.h"
#include "app/studio/frame.h"
#include "app/studio/recorder.h"
#include "app/studio/script_runner.h"
#include "app/studio/settings.h"
#include "app/studio/ui_state.h"
#include "app/studio/view_layout.h"
#include "app/studio/viewport_input.h"
#include "core/mesh/error.h"
#include "render/gl.h"
#include "render/mesh_renderer.h"

namespace meshsmooth::studio {

namespace {

void glfw_error(int code, const char* what) {
  std::fprintf(stderr, "meshsmooth-studio: GLFW error %d: %s\n", code, what);
}

// Paths dropped onto the window, picked up by the frame loop as Open commands.
std::deque<std::string> g_dropped;
void on_drop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) g_dropped.push_back(paths[i]);
}

Command make(CommandKind k, std::string text = {}, long n = 0) {
  Command c;
  c.kind = k;
  c.text = std::move(text);
  c.n = n;
  return c;
}

// What joins the window's parts: each frame the user's commands (panels, keys, pointer, drops)
// go through the dialogs to the document, a script line runs, and the frame is drawn.
class Studio {
 public:
  Studio(GLFWwindow* window, const StudioOptions& options, const Settings& settings)
      : window_(window),
        options_(options),
        frame_(scripted(), options.timing),
        script_(options.script, options.script_path, [window](const std::string& path) {
          // The same function GLFW calls when files are dropped onto the window.
          const char* paths[] = {path.c_str()};
          on_drop(window, 1, paths);
        }) {
    doc_.view.colormap = settings.colormap;
    doc_.view.reversed = settings.reversed;
    doc_.view.show_panels = settings.show_panels;
    doc_.view.show_edges = settings.show_edges;
    doc_.view.nodes = settings.nodes;
    ui_.recent_files = settings.recent_files;
  }
  /// The settings to keep for the next run.
  Settings settings() const;

  int run();

 private:
  bool scripted() const { return !options_.script_path.empty(); }
  std::vector<Region> views() const { return view_regions(doc_.view, ui_.sidebar_width); }
  /// One iteration of the frame loop; false when the loop ends.
  bool frame();
  /// This frame's commands from the user: drops, panels, keys, the pointer.
  std::vector<Command> gather_commands();
  /// Records the session's commands to `path` from now on (--record, File > Record).
  void start_recording(const std::string& path);
  /// File > Record and Stop, asked for by the panel.
  void handle_record_requests();
  /// Adopts a finished background job; a mesh it opened becomes a recent file.
  void adopt_finished_job();
  void fit_if_requested();
  Framebuffer framebuffer() const;
  /// Writes the pending screenshot once the frame shows the complete picture.
  void take_screenshot(const Framebuffer& fb);

  GLFWwindow* window_;
  const StudioOptions& options_;
  Document doc_;
  UiState ui_;
  FrameDrawer frame_;
  ViewportInput input_;
  Dialogs dialogs_;
  ScriptRunner script_;
  std::unique_ptr<SessionRecorder> recorder_;  ///< --record
  bool script_done_ = false;
  int frames_ = 0;
  int exit_code_ = 0;
  bool finished_ = false;
};

Settings Studio::settings() const {
  Settings s;
  s.colormap = doc_.view.colormap;
  s.reversed = doc_.view.reversed;
  s.show_panels = doc_.view.show_panels;
  s.show_edges = doc_.view.show_edges;
  s.nodes = doc_.view.nodes;
  glfwGetWindowSize(window_, &s.width, &s.height);
  s.recent_files = ui_.recent_files;
  return s;
}

int Studio::run() {
  // Interactive: reading, and cycles, run off the UI thread; a script works synchronously.
  doc_.background_jobs = !scripted();
  if (!options_.record_path.empty()) start_recording(options_.record_path);
  if (!options_.mesh_path.empty()) {
    CommandResult res = apply(doc_, make(CommandKind::Open, options_.mesh_path));
    if (!res.ok) {
      std::fprintf(stderr, "meshsmooth-studio: %s\n", res.message.c_str());
      if (scripted()) return 2;
    }
  }
  while (!finished_ && !doc_.quit_requested)
    if (!frame()) break;
  doc_.cancel_job();
  doc_.finish_job();
  if (options_.timing) frame_.print_timing(doc_);
  return exit_code_;
}

bool Studio::frame() {
  if (glfwWindowShouldClose(window_)) {
    if (scripted() || !doc_.has_mesh() || !doc_.dirty()) return false;
    glfwSetWindowShouldClose(window_, GLFW_FALSE);  // ask first: unsaved work
    dialogs_.ask_quit();
  }
  // While a full picture builds up, the next frame draws its next chunks at once.
  // A script waiting for a background job waits for events as the window does (frames as
  // fast as they go would take a core from the job).
  if ((scripted() && !script_.waiting_for_job(doc_)) || frame_.building())
    glfwPollEvents();
  else
    glfwWaitEventsTimeout(0.1);
  const auto start = std::chrono::steady_clock::now();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();

  if (doc_.has_mesh()) doc_.update_inspection();  // the inspector's explanation, when stale
  if (doc_.has_mesh() && ui_.worst_open && doc_.view.show_panels) doc_.update_worst(kWorstListed);
  const std::vector<Command> commands = gather_commands();
  handle_record_requests();
  const auto document_start = std::chrono::steady_clock::now();
  const bool was_busy = doc_.busy();
  adopt_finished_job();
  const bool adopted = was_busy && !doc_.busy();
  for (const Command& c : commands) dialogs_.request(doc_, c);
  if (doc_.playing && doc_.has_mesh() && !doc_.busy()) apply(doc_, make(CommandKind::Step, {}, 1));
  // Script commands start once the UI has laid itself out (two frames), one per frame.
  if (scripted() && frames_ >= 2 && !script_done_) {
    script_done_ = !script_.step(doc_, dialogs_);
    if (script_done_ && script_.exit_code() != 0) {
      exit_code_ = script_.exit_code();
      return false;
    }
  }
  const double document_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - document_start)
          .count();
  const char* note = adopted && doc_.busy()     ? "job adopted, next started"
                     : adopted                  ? "job adopted"
                     : doc_.busy() && !was_busy ? "job started"
                                                : "";
  fit_if_requested();
  frame_.sync(doc_);
  const std::vector<Region> vs = views();
  input_.draw_overlays(doc_, vs);
  draw_help(ui_);
  dialogs_.draw(doc_, ui_);
  dialogs_.draw_error_banner(doc_, vs.front());
  const Framebuffer fb = framebuffer();
  frame_.draw(doc_, vs, fb);
  take_screenshot(fb);
  glfwSwapBuffers(window_);
  if (options_.timing) {
    glFinish();
    frame_.record_frame(
        frames_,
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(),
        document_ms, note);
  }
  ++frames_;
  return !(scripted() && script_done_);
}

std::vector<Command> Studio::gather_commands() {
  std::vector<Command> commands;
  while (!g_dropped.empty()) {
    commands.push_back(make(CommandKind::Open, g_dropped.front()));
    g_dropped.pop_front();
  }
  if (doc_.view.show_panels) draw_panels(doc_, ui_, commands);
  handle_keys(ui_, commands);
  const std::vector<Region> vs = views();
  doc_.view.viewport3d = vs.back().viewport();
  if (!doc_.has_mesh() || scripted())
    input_.clear_hover();  // a script run ignores the mouse
  else
    input_.handle(doc_, vs, frame_.big_mesh() && frame_.camera_moving(), commands);
  return commands;
}

void Studio::start_recording(const std::string& path) {
  recorder_ = std::make_unique<SessionRecorder>(path);  // throws MeshError: path not writable
  doc_.command_applied = [this](const Command& c) { recorder_->applied(doc_, c); };
  ui_.recording = path;
}

void Studio::handle_record_requests() {
  if (ui_.record_stop) {
    recorder_.reset();
    doc_.command_applied = {};
    doc_.log(LogLine::Level::Info, "recorded the session to " + ui_.recording);
    ui_.recording.clear();
    ui_.record_stop = false;
  }
  if (!ui_.record_request) return;
  const std::string path = *ui_.record_request;
  ui_.record_request.reset();
  // A replay starts from the mesh as opened: a session that changed it already could not be
  // replayed from its file.
  if (doc_.has_mesh() && (doc_.undo_depth() > 0 || doc_.busy())) {
    doc_.log(LogLine::Level::Error,
             "record: start recording right after opening a mesh (this one has changes "
             "a replay would not have: export it and open the export)");
    return;
  }
  try {
    start_recording(path);
  } catch (const MeshError& e) {
    doc_.log(LogLine::Level::Error, std::string("record: ") + e.what());
    return;
  }
  if (doc_.has_mesh()) recorder_->adopted_open(doc_.path());
  doc_.log(LogLine::Level::Info, "recording the session to " + path);
}

void Studio::adopt_finished_job() {
  const uint64_t topology = doc_.revisions().topology;
  const long cycle = doc_.cycle();
  const std::optional<Document::AdoptedJob> adopted = doc_.poll_job();
  if (recorder_ && adopted) {
    if (doc_.revisions().topology != topology)
      recorder_->adopted_open(doc_.path());
    else if (adopted->kind == JobKind::Run)
      recorder_->adopted_run(doc_.cycle() - cycle, adopted->cancelled,
                             doc_.smooth_options().stop.cycles);
    else
      recorder_->adopted_cycles(doc_.cycle() - cycle);
  }
  if (!scripted() && doc_.has_mesh() && doc_.revisions().topology != topology)
    add_recent(ui_.recent_files, doc_.path());
}

void Studio::fit_if_requested() {
  if (!doc_.view.fit_requested || !doc_.has_mesh()) return;
  const Viewport vp = views().back().viewport();
  if (doc_.mesh().dim == 3) {
    auto [c, radius] = bounding_sphere(doc_.mesh());
    doc_.view.camera3d.fit(c, radius, vp);
  }
  auto b = mesh_bounds(doc_.mesh());
  doc_.view.camera.fit(b[0], b[1], vp);
  doc_.view.fit_requested = false;
}

Framebuffer Studio::framebuffer() const {
  Framebuffer fb;
  int win_w = 0, win_h = 0;
  glfwGetFramebufferSize(window_, &fb.width, &fb.height);
  glfwGetWindowSize(window_, &win_w, &win_h);
  fb.sx = win_w > 0 ? double(fb.width) / win_w : 1.0;
  fb.sy = win_h > 0 ? double(fb.height) / win_h : 1.0;
  return fb;
}

// A screenshot shows the complete picture: it waits for the last chunks of a full redraw (the
// script holds its next line meanwhile).
void Studio::take_screenshot(const Framebuffer& fb) {
  if (!doc_.pending_screenshot || !frame_.complete()) return;
  std::string error;
  if (render::save_framebuffer_png(fb.width, fb.height, *doc_.pending_screenshot, &error)) {
    doc_.log(LogLine::Level::Info, "screenshot " + *doc_.pending_screenshot);
  } else {
    doc_.log(LogLine::Level::Error, error);
    if (!options_.script.empty()) {
      std::fprintf(stderr, "meshsmooth-studio: %s\n", error.c_str());
      exit_code_ = 2;
      finished_ = true;
    }
  }
  doc_.pending_screenshot.reset();
}

}  // namespace

int run_studio(const StudioOptions& options) {
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) {
    std::fprintf(stderr,
                 "meshsmooth-studio: cannot open a window (no usable display); use the "
                 "command-line tool instead: meshsmooth --help\n");
    return 1;
  }
  const bool scripted = !options.script_path.empty();
  Settings settings;
  const std::string config = scripted ? "" : settings_path();
  std::string warning;
  if (!config.empty()) settings = load_settings(config, &warning);
  if (!warning.empty()) std::fprintf(stderr, "meshsmooth-studio: %s\n", warning.c_str());
  const int width = options.size_given || scripted ? options.width : settings.width;
  const int height = options.size_given || scripted ? options.height : settings.height;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, "meshsmooth studio", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr,
                 "meshsmooth-studio: cannot create an OpenGL 3.3 window; use the command-line "
                 "tool instead: meshsmooth --help\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(options.script_path.empty() ? 1 : 0);
  glfwSetDropCallback(window, on_drop);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // layout is fixed; settings live in our own file
  ImGui::StyleColorsDark();
  if (scripted) {
    // A script's screenshots show what its commands did, never where the pointer happens to
    // be: no cursor drawn, no hover highlight or tooltip (the keys still reach the dialogs).
    glfwSetInputMode(window, GLFW_CURSOR, GLFW_CURSOR_HIDDEN);
    ImGui::GetIO().ConfigFlags |= ImGuiConfigFlags_NoMouse | ImGuiConfigFlags_NoMouseCursorChange;
  }
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int code = 0;
  try {
    Studio studio(window, options, settings);
    code = studio.run();
    std::string error;
    if (!config.empty() && !save_settings(studio.settings(), config, &error))
      std::fprintf(stderr, "meshsmooth-studio: settings not saved: %s\n", error.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "meshsmooth-studio: internal error: %s\n", e.what());
    code = 1;
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

}  // namespace meshsmooth::studio
