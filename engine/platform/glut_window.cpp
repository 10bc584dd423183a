// The interactive window: GLUT (freeglut) turns what the user does into view::InputEvents for the
// Viewer and redraws with the same Renderer as the headless path. GLEW checks the context offers
// what the renderer needs. This file holds no scene logic.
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
#include "output/output_names.hpp"
#include "platform/dri_pin.hpp"
#include "render/readback.hpp"
#include "render/renderer.hpp"
#include "render/view_setup.hpp"
#include "view/input_script.hpp"
#include "view/viewer.hpp"

namespace cg::engine {

namespace {

struct WindowState {
  scene::Scene* scene = nullptr;
  std::unique_ptr<view::Viewer> viewer;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<anim::Animator> animator;
  anim::Frame frame;
  std::string title;
  // Script replay: steps run in order; the clock moves only by their `advance`.
  std::vector<view::ScriptStep> script;
  std::size_t next_step = 0;
  bool scripted = false;
  std::string script_file;
  std::unique_ptr<RunInputs> inputs;  // never overwritten by a screenshot
  int last_ms = 0;
  int fps_frames = 0;
  int fps_since_ms = 0;
  double fps = 0.0;
  int screenshot_count = 0;
  int exit_status = 0;
  bool closing = false;
};

WindowState* g = nullptr;

// `line` is the script line asking for it (0 for the p key).
void save_screenshot(const std::string& path, int line) {
  try {
    const std::string input = g->inputs->input_named(path);
    if (!input.empty()) {
      const std::string what = "screenshot " + shown_path(path) + " is " + input + " of this run; an output never "
                               "overwrites an input";
      if (line > 0) throw UserError(SourcePos{g->script_file, line}, what);
      throw UserError(what);
    }
    write_png(path, render::read_framebuffer(g->viewer->width(), g->viewer->height()));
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
  g->renderer.reset();  // GL objects go while their context still exists
  glutLeaveMainLoop();
}

// Runs script steps up to the next one that needs a drawn frame; returns the screenshot step to
// take after this frame is drawn, if any.
std::optional<view::ScriptStep> run_script() {
  while (g->next_step < g->script.size()) {
    const view::ScriptStep& s = g->script[g->next_step++];
    switch (s.kind) {
      case view::ScriptStep::Kind::kEvent: g->viewer->handle(s.event); break;
      case view::ScriptStep::Kind::kAdvance: g->viewer->update(s.seconds); return std::nullopt;
      case view::ScriptStep::Kind::kScreenshot: return s;
      case view::ScriptStep::Kind::kQuit: close_window(); return std::nullopt;
    }
  }
  return std::nullopt;
}

void update_title(int now_ms) {
  ++g->fps_frames;
  if (now_ms - g->fps_since_ms < 500) return;
  g->fps = 1000.0 * g->fps_frames / (now_ms - g->fps_since_ms);
  g->fps_frames = 0;
  g->fps_since_ms = now_ms;
  char text[256];
  const view::SceneClock& c = g->viewer->clock();
  std::snprintf(text, sizeof text, "%s - %.0f fps - t=%.1f s%s - %s camera", g->title.c_str(), g->fps,
                c.time(), c.paused() ? " (paused)" : "", view::camera_mode_name(g->viewer->mode()));
  glutSetWindowTitle(text);
}

void display() {
  if (g->closing) return;
  std::optional<view::ScriptStep> screenshot;
  const int now = glutGet(GLUT_ELAPSED_TIME);
  if (g->scripted) screenshot = run_script();
  else g->viewer->update((now - g->last_ms) / 1000.0);
  g->last_ms = now;
  if (g->closing) return;

  view::Viewer& v = *g->viewer;
  g->animator->evaluate(v.clock().time(), g->frame);
  g->renderer->draw(g->frame, render::view_from_camera(v.camera(), v.width(), v.height()), v.options());
  if (screenshot) save_screenshot(screenshot->path, screenshot->line);
  if (v.take_screenshot_request()) {
    char name[64];
    std::snprintf(name, sizeof name, "screenshot-%03d.png", g->screenshot_count++);
    save_screenshot(name, 0);
  }
  if (v.take_help_request()) std::fputs(view::key_bindings_text().c_str(), stdout);
  const std::string message = v.take_message();
  if (!message.empty()) std::printf("%s\n", message.c_str());
  std::fflush(stdout);
  glutSwapBuffers();
  update_title(now);
  if (v.quit_requested()) close_window();
}

char lower(unsigned char key) { return static_cast<char>(key >= 'A' && key <= 'Z' ? key - 'A' + 'a' : key); }

view::SpecialKey special_of(int key) {
  switch (key) {
    case GLUT_KEY_LEFT: return view::SpecialKey::kLeft;
    case GLUT_KEY_RIGHT: return view::SpecialKey::kRight;
    case GLUT_KEY_UP: return view::SpecialKey::kUp;
    case GLUT_KEY_DOWN: return view::SpecialKey::kDown;
    case GLUT_KEY_F1: return view::SpecialKey::kF1;
    default: return view::SpecialKey::kNone;
  }
}

void send(const view::InputEvent& e) {
  if (!g->closing && !g->scripted) g->viewer->handle(e);
}

void install_callbacks() {
  glutDisplayFunc(display);
  glutIdleFunc([] { glutPostRedisplay(); });
  // Resizes always reach the viewer (they come from the window system, not the user's script).
  glutReshapeFunc([](int w, int h) { g->viewer->handle(view::InputEvent::resize(w, h)); });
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
  glutCloseFunc(close_window);
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

int run_window(scene::Scene& scene, const EngineOptions& options, int argc, char** argv) {
  WindowState state;
  g = &state;
  state.scene = &scene;
  if (!options.script.empty()) {
    state.script = view::parse_input_script(read_file(options.script, view::kMaxScriptFileBytes, "input script"),
                                            options.script);
    state.scripted = true;
    state.script_file = options.script;
  }
  state.inputs = std::make_unique<RunInputs>(scene, options.script);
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
  state.renderer = std::make_unique<render::Renderer>(scene);
  state.animator = std::make_unique<anim::Animator>(scene);
  for (const std::string& w : state.renderer->warnings()) std::fprintf(stderr, "%s\n", message_line(w).c_str());
  if (!state.scripted) std::fputs(view::key_bindings_text().c_str(), stdout);
  std::fflush(stdout);
  install_callbacks();
  state.last_ms = state.fps_since_ms = glutGet(GLUT_ELAPSED_TIME);
  glutMainLoop();
  g = nullptr;
  return state.exit_status;
}

}  // namespace cg::engine
