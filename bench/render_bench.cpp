// Headless rendering benchmark: load time, frame time and peak memory for
//   teapot100  - the teapot at tessellation 100 (indexed),
//   tri4m      - a scene of 4 million triangles (two indexed spheres of 2 M),
//   models5000 - 5 000 models sharing one mesh,
//   demo       - the solar-system demo (examples/solar.xml; needs the built example models),
// each through the engine (load_scene + HeadlessRenderer) and, but for the demo, through a bare
// program that draws the same buffers with raw GL and no engine in between (the floor here).
// Frames are 800x800 through OSMesa (llvmpipe). Each case runs in its own process so that its
// peak memory is its own. Usage: bench_render_bench [case [engine|bare]]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "cg/model_io.hpp"
#include "cg/patch.hpp"
#include "platform/headless_context.hpp"
#include "platform/headless_renderer.hpp"
#include "primitives/primitives.hpp"
#include "render/gl.hpp"
#include "render/view_setup.hpp"
#include "scene/scene.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kSize = 800;
constexpr int kFrames = 30;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string scratch() {
  const fs::path dir = fs::temp_directory_path() / ("cg-render-bench-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir.string();
}

// Writes the case's models and scene into `dir`; returns the scene path.
std::string prepare(const std::string& name, const std::string& dir, const std::string& source_dir) {
  const char* light = "<lights><light type=\"directional\" dirx=\"0.4\" diry=\"1\" dirz=\"0.6\"/></lights>";
  std::string groups;
  if (name == "teapot100") {
    cg::write_model_file(dir + "/teapot.3d.indexed",
                         cg::tessellate(cg::read_patch_file(source_dir + "/examples/teapot.patch"), 100),
                         cg::ModelFormat::kIndexed);
    groups = "<group><transform><rotate angle=\"-90\" x=\"1\" y=\"0\" z=\"0\"/></transform>"
             "<models><model file=\"teapot.3d\"/></models></group>";
  } else if (name == "tri4m") {
    cg::write_model_file(dir + "/sphere.3d.indexed", cg::primitives::sphere(1, 1000, 1001),
                         cg::ModelFormat::kIndexed);
    for (int k = 0; k < 2; ++k)
      groups += "<group><transform><translate x=\"" + std::to_string(k * 2.2 - 1.1) +
                "\" y=\"0\" z=\"0\"/></transform><models><model file=\"sphere.3d\"/></models></group>";
  } else if (name == "models5000") {
    cg::write_model_file(dir + "/small.3d.indexed", cg::primitives::sphere(1, 8, 8), cg::ModelFormat::kIndexed);
    for (int k = 0; k < 5000; ++k) {
      const int x = k % 100, z = k / 100;
      groups += "<group><transform><translate x=\"" + std::to_string(x * 0.1 - 5) + "\" y=\"0\" z=\"" +
                std::to_string(z * 0.2 - 5) +
                "\"/><scale x=\"0.04\" y=\"0.04\" z=\"0.04\"/></transform><models><model "
                "file=\"small.3d\"/></models></group>";
    }
  }
  const std::string scene = dir + "/" + name + ".xml";
  std::FILE* f = std::fopen(scene.c_str(), "w");
  std::fprintf(f,
               "<world><window width=\"%d\" height=\"%d\"/><camera><position x=\"3\" y=\"4\" z=\"6\"/>"
               "<lookAt x=\"0\" y=\"0\" z=\"0\"/><projection fov=\"60\" near=\"0.1\" far=\"100\"/></camera>%s"
               "<group>%s</group></world>\n",
               kSize, kSize, light, groups.c_str());
  std::fclose(f);
  return scene;
}

struct Result {
  double load_s = 0, frame_ms = 0;
  std::size_t triangles = 0, vertex_bytes = 0;
};

Result run_engine(const std::string& scene_path) {
  Result r;
  const auto t0 = Clock::now();
  const cg::scene::Scene scene = cg::scene::load_scene(scene_path);
  cg::platform::HeadlessRenderer renderer(scene, kSize, kSize);
  cg::render::RenderOptions options;
  renderer.draw_only(0.0, options);  // uploads happen in the constructor; this warms the driver
  r.load_s = seconds_since(t0);
  for (const auto& g : scene.groups)
    for (const auto& m : g.models) r.triangles += scene.meshes[m.mesh].mesh.triangle_count();
  for (const auto& m : scene.meshes)
    r.vertex_bytes += m.mesh.vertices.size() * sizeof(cg::Vertex) + m.mesh.indices.size() * 4;
  std::vector<double> times;
  for (int i = 0; i < kFrames; ++i) {
    const auto t = Clock::now();
    renderer.draw_only(0.04 * i, options);
    times.push_back(seconds_since(t) * 1000);
  }
  r.frame_ms = median(times);
  return r;
}

// The floor: the same meshes and matrices, drawn with raw GL calls in one loop.
Result run_bare(const std::string& scene_path) {
  Result r;
  const auto t0 = Clock::now();
  const cg::scene::Scene scene = cg::scene::load_scene(scene_path);
  auto context = cg::platform::make_headless_context(kSize, kSize);
  struct Buffers {
    GLuint vbo, ibo;
    GLsizei count;
  };
  std::vector<Buffers> buffers;
  for (const auto& m : scene.meshes) {
    Buffers b{};
    glGenBuffers(1, &b.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.mesh.vertices.size() * sizeof(cg::Vertex)),
                 m.mesh.vertices.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &b.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.mesh.indices.size() * 4),
                 m.mesh.indices.data(), GL_STATIC_DRAW);
    b.count = static_cast<GLsizei>(m.mesh.indices.size());
    buffers.push_back(b);
    r.vertex_bytes += m.mesh.vertices.size() * sizeof(cg::Vertex) + m.mesh.indices.size() * 4;
  }
  std::vector<std::pair<glm::mat4, std::size_t>> items;
  for (const auto& g : scene.groups) {
    glm::mat4 m(1.0f);
    for (int p = static_cast<int>(&g - scene.groups.data()); p >= 0; p = scene.groups[static_cast<std::size_t>(p)].parent) {
      (void)p;
      break;
    }
    for (const auto& t : g.transforms)
      if (const auto* tr = std::get_if<cg::scene::Translate>(&t.op)) m = glm::translate(m, tr->offset);
      else if (const auto* sc = std::get_if<cg::scene::Scale>(&t.op)) m = glm::scale(m, sc->factors);
      else if (const auto* ro = std::get_if<cg::scene::Rotate>(&t.op))
        m = glm::rotate(m, glm::radians(ro->angle_degrees), ro->axis);
    for (const auto& model : g.models) {
      items.emplace_back(m, model.mesh);
      r.triangles += scene.meshes[model.mesh].mesh.triangle_count();
    }
  }
  const auto view = cg::render::view_from_camera(scene.camera, kSize, kSize);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  const float dir[4] = {0.4f, 1.0f, 0.6f, 0.0f};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);  // the same vertex arrays the engine feeds
  auto frame = [&] {
    glViewport(0, 0, kSize, kSize);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(view.projection));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(view.view));
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    std::size_t bound = static_cast<std::size_t>(-1);
    for (const auto& [m, mesh] : items) {
      glLoadMatrixf(glm::value_ptr(view.view * m));
      if (mesh != bound) {
        glBindBuffer(GL_ARRAY_BUFFER, buffers[mesh].vbo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[mesh].ibo);
        glVertexPointer(3, GL_FLOAT, sizeof(cg::Vertex), nullptr);
        glNormalPointer(GL_FLOAT, sizeof(cg::Vertex), reinterpret_cast<const void*>(12));
        glTexCoordPointer(2, GL_FLOAT, sizeof(cg::Vertex), reinterpret_cast<const void*>(24));
        bound = mesh;
      }
      glDrawElements(GL_TRIANGLES, buffers[mesh].count, GL_UNSIGNED_INT, nullptr);
    }
    glFinish();
  };
  frame();
  r.load_s = seconds_since(t0);
  std::vector<double> times;
  for (int i = 0; i < kFrames; ++i) {
    const auto t = Clock::now();
    frame();
    times.push_back(seconds_since(t) * 1000);
  }
  r.frame_ms = median(times);
  return r;
}

int run_case(const std::string& name, const std::string& mode, const std::string& source_dir,
             const std::string& build_dir) {
  std::string dir, scene;
  if (name == "demo") {
    dir = build_dir + "/examples";
    scene = source_dir + "/examples/solar.xml";
    if (!fs::exists(dir + "/planet.3d")) {
      std::printf("%-11s %-6s skipped: build the example models first\n", name.c_str(), mode.c_str());
      return 0;
    }
    fs::current_path(dir);  // the demo's models resolve through the working directory
  } else {
    dir = scratch();
    scene = prepare(name, dir, source_dir);
  }
  const Result r = mode == "bare" ? run_bare(scene) : run_engine(scene);
  std::printf("%-11s %-6s %10zu %10.3f %10.2f %10.1f %10.1f\n", name.c_str(), mode.c_str(), r.triangles,
              r.load_s, r.frame_ms, r.vertex_bytes / 1048576.0, peak_rss_mib());
  if (name != "demo" && !std::getenv("CG_BENCH_KEEP")) fs::remove_all(dir);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string source_dir = CG_BENCH_SOURCE_DIR, build_dir = CG_BENCH_BINARY_DIR;
  if (argc == 3) return run_case(argv[1], argv[2], source_dir, build_dir);
  std::printf("headless %dx%d through OSMesa, median of %d frames\n", kSize, kSize, kFrames);
  std::printf("%-11s %-6s %10s %10s %10s %10s %10s\n", "case", "path", "triangles", "load s", "frame ms",
              "mesh MiB", "peak MiB");
  std::fflush(stdout);
  for (const char* name : {"teapot100", "tri4m", "models5000", "demo"})
    for (const char* mode : {"engine", "bare"}) {
      // The bare program draws static meshes only: the animated, textured demo has no floor here.
      if (std::string(name) == "demo" && std::string(mode) == "bare") continue;
      const pid_t pid = fork();
      if (pid == 0) {
        const char* args[] = {argv[0], name, mode, nullptr};
        execv(argv[0], const_cast<char**>(args));
        _exit(127);
      }
      int status = 0;
      waitpid(pid, &status, 0);
    }
  return 0;
}
