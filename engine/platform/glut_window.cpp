// The interactive window: GLUT (freeglut) turns what the user does into view::InputEvents, which
// go to the ImGui panel first and, unless it keeps them, to the Viewer; each frame redraws with
// the same Renderer as the headless path into the view (the part of the window the panel leaves,
// view::lay_out_panel), then the panel beside it. Clicks are picked in the view's own
// coordinates. GLEW checks the context offers what the renderer needs. This file holds no scene
// logic.
#include <GL/glew.h>
// GLEW first: it must come before any other GL header.
#include <GL/freeglut.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "anim/evaluate.hpp"
#include "cg/error.hpp"
#include "cg/image.hpp"
#include "cg/text.hpp"
#include "headless_main.hpp"
#include "output/inputs_guard.hpp"
#include "platform/dri_pin.hpp"
#include "platform/live_scene.hpp"
#include "render/highlight.hpp"
#include "render/picking.hpp"
#include "render/readback.hpp"
#include "render/renderer.hpp"
#include "render/view_setup.hpp"
#include "ui/imgui_layer.hpp"
#include "ui/panel.hpp"
#include "ui/status_strip.hpp"
#include "view/frame_times.hpp"
#include "view/input_script.hpp"
#include "view/scene_outline.hpp"
#include "view/script_player.hpp"
#include "view/selection.hpp"
#include "view/view_rect.hpp"
#include "view/viewer.hpp"

namespace cg::engine {

namespace {

struct WindowState {
  std::unique_ptr<platform::LiveScene> live;
  std::unique_ptr<view::Viewer> viewer;
  std::unique_ptr<ui::ImGuiLayer> imgui;
  ui::Panel panel;
  ui::StatusStrip status;
  view::ViewRect view_rect;  // where the last frame drew the scene (window pixels, top-left origin)
  anim::Frame frame;
  render::FrameStats stats;  // the last frame's, for the title and the panel
  view::FrameTimes frame_times;
  double cycle = 0.0;  // of the scene now shown
  std::string title;
  // Script replay: the clock moves only by the script's `advance` steps.
  std::unique_ptr<view::ScriptPlayer> script;
  bool scripted = false;
  bool drawn_once = false;  // a script starts after the first frame, as a person would
  std::string script_file;  // for the places of its screenshots' errors
  int last_ms = 0;
  int title_since_ms = -1000000;
  int screenshot_count = 0;
  int exit_status = 0;
  bool closing = false;
};

WindowState* g = nullptr;

double seconds_now() { return glutGet(GLUT_ELAPSED_TIME) / 1000.0; }

// `line` is the script line asking for it (0 for the p key). `view_only`: the 3D view alone (what
// the p key saves), else the whole window as shown (a script's screenshot: the panel included).
void save_screenshot(const std::string& path, int line, bool view_only) {
  try {
    // The scene now shown (it may have been reloaded) names the inputs.
    const std::string refusal = overwrite_refusal(RunInputs(g->live->scene(), g->script_file), path);
    if (!refusal.empty()) {
      const std::string what = "screenshot " + shown_path(path) + " is " + refusal;
      if (line > 0) throw UserError(SourcePos{g->script_file, line}, what);
      throw UserError(what);
    }
    const view::ViewRect& r = g->view_rect;
    if (view_only)
      write_png(path, render::read_framebuffer_area(r.x, g->viewer->height() - r.y - r.height, r.width, r.height));
    else
      write_png(path, render::read_framebuffer(g->viewer->width(), g->viewer->height()));
    if (view_only)
      std::printf("wrote %s (the 3D view, %dx%d; t=%g s)\n", shown_path(path).c_str(), r.width, r.height,
                  g->viewer->clock().time());
    else
      std::printf("wrote %s (t=%g s)\n", shown_path(path).c_str(), g->viewer->clock().time());
  } catch (const UserError& e) {
    std::fprintf(stderr, "engine: %s\n", message_line(e.what()).c_str());
    if (g->scripted) g->exit_status = 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "engine: out of memory for a %dx%d screenshot\n", g->viewer->width(), g->viewer->height());
    if (g->scripted) g->exit_status = 1;
  }
}

void close_window() {
  if (g->closing) return;
  g->closing = true;
  g->imgui.reset();  // GL objects go while their context still exists
  g->live->release_gl();
  glutLeaveMainLoop();
}

// Every input event, the user's or the script's: the panel first, then (unless the panel keeps
// it) the viewer. Resizes reach both.
void route(const view::InputEvent& e) {
  bool kept = false;
  if (g->imgui && (g->viewer->panel_visible() || e.type == view::InputEvent::Type::kResize))
    kept = g->imgui->feed(e);
  if (!kept) g->viewer->handle(e);
}

class ScriptHost : public view::ScriptPlayer::Host {
 public:
  void dispatch(const view::InputEvent& event) override { route(event); }
  void advance(double seconds) override { g->viewer->update(seconds); }
  std::optional<std::pair<int, int>> panel_control(const std::string& label) const override {
    if (!g->viewer->panel_visible()) return std::nullopt;
    return g->panel.control_centre(label);
  }
  int reload_outcomes() const override { return g->live->reload().outcomes(); }
  bool reload_pending() const override { return g->live->reload().pending(); }
  double now() const override { return seconds_now(); }
};

void update_title(int now_ms, bool force) {
  if (!force && now_ms - g->title_since_ms < 500) return;
  g->title_since_ms = now_ms;
  const view::SceneClock& c = g->viewer->clock();
  char text[256];
  std::snprintf(text, sizeof text, "%s - %.0f fps - t=%.1f s%s - %s camera - %zu models drawn, %zu culled",
                g->title.c_str(), g->frame_times.fps(), c.time(), c.paused() ? " (paused)" : "",
                view::camera_mode_name(g->viewer->mode()), g->stats.models_drawn, g->stats.models_culled);
  std::string title = text;
  const std::string& error = g->live->reload().error();
  if (!error.empty()) title = g->title + " - RELOAD FAILED: " + error;
  glutSetWindowTitle(title.c_str());
}

// The selection under a click at window pixel (x, y), answered by drawing the frame's models as
// indices; a click outside the view (on what the panel left of the window) picks nothing.
void pick(const render::ViewSetup& view, int x, int y) {
  const view::ViewRect& r = g->view_rect;
  if (!r.contains(x, y)) return;
  scene::Scene& scene = g->live->scene();
  const auto item = render::pick_item(g->live->renderer(), g->frame, view, g->viewer->options(), x - r.x, y - r.y);
  const view::Selection s = item ? view::selection_of_item(scene, g->frame, *item) : view::Selection{};
  g->viewer->select(s, view::describe(scene, s));
}

// The frame's input: the script's next steps once the first frame is drawn, or else the time
// passed. False when the window is closing (the script ended or failed).
bool take_input(int now, view::ScriptPlayer::FrameWork& work) {
  if (g->scripted && g->drawn_once) {
    ScriptHost host;
    work = g->script->run(host);
    if (!work.error.empty()) {
      std::fprintf(stderr, "engine: %s\n", message_line(work.error).c_str());
      g->exit_status = 1;
      close_window();
      return false;
    }
    if (work.quit) {
      close_window();
      return false;
    }
  } else if (!g->scripted) {
    g->viewer->update((now - g->last_ms) / 1000.0);
  }
  return true;
}

// The panel and the status strip, then the scene in the view at the clock's time, the pick a click
// asked for and the selection's outline. The panel is laid out first, so what it changes (its
// width too) shows in this very frame.
void draw_frame(view::Viewer& v, int now) {
  const bool panel = g->imgui && v.panel_visible();
  const bool strip = g->imgui && g->status.update(g->live->reload().error(), now / 1000.0);
  if (panel || strip) g->imgui->begin_frame();
  if (panel) {
    ui::PanelInput in{v, g->live->scene(), g->stats, g->frame_times, g->live->warnings(),
                      g->live->reload().error(), g->cycle};
    g->panel.draw(in);
  }
  const view::PanelLayout layout = g->panel.layout(v.width(), v.height(), panel);
  g->view_rect = layout.view;
  if (strip) g->status.draw(layout.view);

  scene::Scene& scene = g->live->scene();
  g->live->animator().evaluate(v.clock().time(), g->frame);
  v.track(view::selection_centre(scene, g->frame, v.selection()));
  const view::ViewRect& r = layout.view;
  const render::ViewSetup view = render::view_in_window(v.camera(), r.x, r.y, r.width, r.height, v.height());
  if (const auto at = v.take_pick_request()) pick(view, at->first, at->second);
  if (layout.mode != view::PanelMode::kHidden) {  // what the view leaves: the panel's background
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, v.width(), v.height());
    const glm::vec3& bg = v.options().background;
    glClearColor(bg.r, bg.g, bg.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  g->stats = g->live->renderer().draw(g->frame, view, v.options());
  render::draw_highlight(g->live->renderer(), g->frame, view, v.options(),
                         view::selected_items(scene, g->frame, v.selection()));
  if (panel || strip) g->imgui->end_frame();
}

// What the script and the keys asked of the frame just drawn: screenshots, the help, the message.
void carry_out_requests(const view::ScriptPlayer::FrameWork& work, view::Viewer& v) {
  if (work.screenshot) save_screenshot(*work.screenshot, work.screenshot_line, false);
  if (v.take_screenshot_request()) {
    char name[64];
    std::snprintf(name, sizeof name, "screenshot-%03d.png", g->screenshot_count++);
    save_screenshot(name, 0, true);
  }
  if (v.take_help_request()) std::fputs(view::commands_text().c_str(), stdout);
  const std::string message = v.take_message();
  if (!message.empty()) std::printf("%s\n", message.c_str());
  std::fflush(stdout);
}

void display() {
  if (g->closing) return;
  const int now = glutGet(GLUT_ELAPSED_TIME);
  view::ScriptPlayer::FrameWork work;
  if (!take_input(now, work)) return;
  g->drawn_once = true;
  if (now > g->last_ms) g->frame_times.add((now - g->last_ms) / 1000.0);
  g->last_ms = now;

  view::Viewer& v = *g->viewer;
  const auto reload = g->live->update(now / 1000.0, v);
  if (reload == platform::LiveScene::Outcome::kReloaded) g->cycle = view::scene_cycle(g->live->scene());
  if (reload != platform::LiveScene::Outcome::kNothing) update_title(now, true);

  draw_frame(v, now);
  carry_out_requests(work, v);
  glutSwapBuffers();
  update_title(now, false);
  if (v.quit_requested()) close_window();
}

char lower(unsigned char key) { return static_cast<char>(key >= 'A' && key <= 'Z' ? key - 'A' + 'a' : key); }

view::SpecialKey special_of(int key) {
  switch (key) {
    case GLUT_KEY_LEFT: return view::SpecialKey::kLeft;
    case GLUT_KEY_RIGHT: return view::SpecialKey::kRight;
    case GLUT_KEY_UP: return view::SpecialKey::kUp;
    case GLUT_KEY_DOWN: return view::SpecialKey::kDown;
    case GLUT_KEY_PAGE_UP: return view::SpecialKey::kPageUp;
    case GLUT_KEY_PAGE_DOWN: return view::SpecialKey::kPageDown;
    case GLUT_KEY_HOME: return view::SpecialKey::kHome;
    case GLUT_KEY_F1: return view::SpecialKey::kF1;
    case GLUT_KEY_CTRL_L:
    case GLUT_KEY_CTRL_R: return view::SpecialKey::kCtrl;
    case GLUT_KEY_SHIFT_L:
    case GLUT_KEY_SHIFT_R: return view::SpecialKey::kShift;
    default: return view::SpecialKey::kNone;
  }
}

// The user's input; ignored while a script plays.
void send(const view::InputEvent& e) {
  if (!g->closing && !g->scripted) route(e);
}

void install_callbacks() {
  glutDisplayFunc(display);
  glutIdleFunc([] { glutPostRedisplay(); });
  // Resizes always get through (they come from the window system, not the user's script).
  glutReshapeFunc([](int w, int h) {
    if (!g->closing) route(view::InputEvent::resize(w, h));
  });
  glutKeyboardFunc([](unsigned char k, int, int) { send(view::InputEvent::key_event(lower(k), true)); });
  glutKeyboardUpFunc([](unsigned char k, int, int) { send(view::InputEvent::key_event(lower(k), false)); });
  glutSpecialFunc([](int k, int, int) { send(view::InputEvent::special_event(special_of(k), true)); });
  glutSpecialUpFunc([](int k, int, int) { send(view::InputEvent::special_event(special_of(k), false)); });
  glutMouseFunc([](int button, int state, int x, int y) {
    if (button == 3 || button == 4) {  // freeglut reports the wheel as buttons 3 (up) and 4
      if (state == GLUT_DOWN) send(view::InputEvent::wheel_event(button == 3 ? 1 : -1));
      return;
    }
    const view::MouseButton b = button == GLUT_LEFT_BUTTON     ? view::MouseButton::kLeft
                                : button == GLUT_MIDDLE_BUTTON ? view::MouseButton::kMiddle
                                                               : view::MouseButton::kRight;
    send(view::InputEvent::mouse_button(b, state == GLUT_DOWN, x, y));
  });
  glutMotionFunc([](int x, int y) { send(view::InputEvent::mouse_move(x, y)); });
  glutPassiveMotionFunc([](int x, int y) { send(view::InputEvent::mouse_move(x, y)); });
  glutCloseFunc(close_window);
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

// Takes the scene over (it is reloaded in place when its files change); `scene` is left empty.
int run_window(scene::Scene& scene, const EngineOptions& options, int argc, char** argv) {
  WindowState state;
  g = &state;
  if (!options.script.empty()) {
    state.script = std::make_unique<view::ScriptPlayer>(
        view::parse_input_script(read_file(options.script, view::kMaxScriptFileBytes, "input script"), options.script),
        options.script);
    state.scripted = true;
    state.script_file = options.script;
  }
  const int width = options.width > 0 ? options.width : scene.window.width;
  const int height = options.height > 0 ? options.height : scene.window.height;
  const render::RenderOptions render_options = view::initial_window_options(options.render);

  glutInit(&argc, argv);
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
  glutInitWindowSize(width, height);
  state.title = base_name(scene.file);
  glutCreateWindow(state.title.c_str());
  platform::pin_dri_drivers();
  const GLenum glew = glewInit();
  // GLEW_ERROR_NO_GLX_DISPLAY cannot happen here (GLUT made a GLX window); any other error or a
  // context without vertex buffer objects is the end.
  if (glew != GLEW_OK || !GLEW_VERSION_1_5) {
    std::fprintf(stderr, "engine: this OpenGL (%s) lacks what the renderer needs (1.5 with VBOs)\n",
                 reinterpret_cast<const char*>(glGetString(GL_VERSION)));
    return 1;
  }
  state.viewer = std::make_unique<view::Viewer>(scene.camera, render_options, options.time, width, height);
  state.viewer->set_panel_visible(options.ui);
  state.live = std::make_unique<platform::LiveScene>(std::move(scene), load_options(options));
  state.cycle = view::scene_cycle(state.live->scene());
  state.imgui = std::make_unique<ui::ImGuiLayer>(width, height);
  for (const std::string& w : state.live->renderer().warnings()) std::fprintf(stderr, "%s\n", message_line(w).c_str());
  if (!state.scripted) std::fputs(view::commands_text().c_str(), stdout);
  std::fflush(stdout);
  install_callbacks();
  state.last_ms = glutGet(GLUT_ELAPSED_TIME);
  glutMainLoop();
  g = nullptr;
  return state.exit_status;
}

}  // namespace cg::engine
