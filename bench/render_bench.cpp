// Headless rendering benchmark, every figure from runs in turn. Cases:
//   teapot100  - the teapot at tessellation 100 (indexed), one model,
//   tri4m      - 4 million triangles (two indexed spheres of 2 M),
//   models5000 - 5 000 models sharing one small mesh,
//   belt100k   - an asteroid belt of 100 000 bodies, the camera looking at about a tenth of it,
//   demo       - the solar-system demo (examples/solar.xml; needs the built example models).
// Part 1, engine against bare: each case but the demo runs in a child process through the engine
// (load_scene + HeadlessRenderer, frustum culling off so both draw the same models) and through
// a bare program that draws the same buffers with raw GL calls and no engine in between (the
// floor), alternately, `rounds` pairs; each process takes the median of its frames. Printed:
// the median of the pairs' engine/bare ratios with their spread, and each side's medians.
// Part 2, frustum culling: the belt, the demo and models5000 in one process each, frames drawn
// in turn with the engine's culling on and off (same camera, same t); for the flat scenes (not
// the demo) also the engine looking away from everything, the bare program drawing only what the
// engine's culling keeps (one draw call each, and merged into one buffer and one call), and an
// empty frame: what culling can reach on this rasteriser, beside what it does reach. Medians of the rounds' ratios, with their spread.
// Frames are 800x800 through OSMesa (llvmpipe).
// Usage: bench_render_bench [rounds]            (default 5)
//        bench_render_bench CASE engine|bare|culling   (one child run; prints one RESULT line)
//        bench_render_bench CASE culled   (only frames with culling on: the run to profile)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "cg/model_io.hpp"
#include "cg/patch.hpp"
#include "platform/headless_context.hpp"
#include "platform/headless_renderer.hpp"
#include "primitives/primitives.hpp"
#include "render/gl.hpp"
#include "cull/frustum.hpp"
#include "render/view_setup.hpp"
#include "scene/scene.hpp"
#include "tools/machine_info.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kSize = 800;

int frames_for(const std::string& name) {
  if (name == "belt100k") return 7;
  if (name == "tri4m") return 15;
  return 30;
}

// Rounds of the culling runs (each round draws every variant once).
int culling_rounds(const std::string& name) { return name == "belt100k" ? 11 : 30; }

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::string scratch() {
  const fs::path dir = fs::temp_directory_path() / ("cg-render-bench-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir.string();
}



std::string translate_scale(float x, float y, float z, float s) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "<translate x=\"%g\" y=\"%g\" z=\"%g\"/><scale x=\"%g\" y=\"%g\" z=\"%g\"/>", x, y,
                z, s, s, s);
  return buf;
}

// Writes the case's models and scene into `dir`; returns the scene path.
std::string prepare(const std::string& name, const std::string& dir, const std::string& source_dir) {
  const char* light = "<lights><light type=\"directional\" dirx=\"0.4\" diry=\"1\" dirz=\"0.6\"/></lights>";
  std::string camera = "<position x=\"3\" y=\"4\" z=\"6\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>"
                       "<projection fov=\"60\" near=\"0.1\" far=\"100\"/>";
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
      groups += "<group><transform>" + translate_scale(x * 0.1f - 5, 0, z * 0.2f - 5, 0.04f) +
                "</transform><models><model file=\"small.3d\"/></models></group>";
    }
  } else if (name == "belt100k") {
    // A ring of radius 40 to 60 around the origin, seen from near its centre looking out along
    // +x with a 36-degree view: about a tenth of the ring's angle is in view.
    cg::write_model_file(dir + "/rock.3d.indexed", cg::primitives::sphere(1, 6, 4), cg::ModelFormat::kIndexed);
    std::uint32_t state = 20240601u;
    auto random01 = [&] {
      state = state * 1664525u + 1013904223u;
      return static_cast<float>(state >> 8) / 16777216.0f;
    };
    groups.reserve(100000 * 200);
    for (int k = 0; k < 100000; ++k) {
      const float angle = random01() * 6.2831853f, radius = 40 + 20 * random01();
      groups += "<group><transform>" +
                translate_scale(radius * std::cos(angle), 3 * random01() - 1.5f, radius * std::sin(angle),
                                0.08f + 0.2f * random01()) +
                "</transform><models><model file=\"rock.3d\"/></models></group>";
    }
    camera = "<position x=\"0\" y=\"6\" z=\"0\"/><lookAt x=\"50\" y=\"0\" z=\"0\"/>"
             "<projection fov=\"36\" near=\"0.1\" far=\"200\"/>";
  }
  const std::string scene = dir + "/" + name + ".xml";
  std::FILE* f = std::fopen(scene.c_str(), "w");
  std::fprintf(f, "<world><window width=\"%d\" height=\"%d\"/><camera>%s</camera>%s<group>%s</group></world>\n",
               kSize, kSize, camera.c_str(), light, groups.c_str());
  std::fclose(f);
  return scene;
}

// A median with the smallest and largest value.
struct Spread {
  double median = 0, lo = 0, hi = 0;
};

Spread spread_of(const std::vector<double>& v) {
  return {median(v), *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end())};
}

struct Result {
  double load_s = 0, frame_ms = 0, peak_mib = 0;
  std::size_t triangles = 0, drawn = 0, culled = 0;
  // Culling runs only: frame medians (ms) and ratios over the full engine frame of each round.
  double culled_ms = 0, away_ms = 0, kept_ms = 0, merged_ms = 0, empty_ms = 0;
  Spread on_off, away_off, kept_off, merged_off, empty_off, on_kept;
  std::size_t flat = 0, away_drawn = 0, bare_drawn = 0;  // flat 0: no bare runs (the ratios above unset)
};

// Through the engine: load_scene + HeadlessRenderer, culling off (the bare program culls nothing).
Result run_engine(const std::string& scene_path, int frames) {
  Result r;
  const auto t0 = Clock::now();
  const cg::scene::Scene scene = cg::scene::load_scene(scene_path);
  cg::platform::HeadlessRenderer renderer(scene, kSize, kSize);
  cg::render::RenderOptions options;
  options.frustum_culling = false;
  renderer.draw_only(0.0, options);  // uploads happen in the constructor; this warms the driver
  r.load_s = seconds_since(t0);
  std::vector<double> times;
  for (int i = 0; i < frames; ++i) {
    const auto t = Clock::now();
    renderer.draw_only(0.04 * i, options);
    times.push_back(seconds_since(t) * 1000);
  }
  r.frame_ms = median(times);
  r.triangles = renderer.last_stats().triangles;
  r.drawn = renderer.last_stats().models_drawn;
  return r;
}

// Through the engine with culling on, only: the frames to profile (perf record ... CASE culled).
Result run_culled(const std::string& scene_path, int frames) {
  Result r;
  const auto t0 = Clock::now();
  const cg::scene::Scene scene = cg::scene::load_scene(scene_path);
  cg::platform::HeadlessRenderer renderer(scene, kSize, kSize);
  const cg::render::RenderOptions options;
  renderer.draw_only(0.0, options);
  r.load_s = seconds_since(t0);
  std::vector<double> times;
  for (int i = 0; i < frames; ++i) {
    const auto t = Clock::now();
    renderer.draw_only(0.04 * i, options);
    times.push_back(seconds_since(t) * 1000);
  }
  r.culled_ms = median(times);
  r.drawn = renderer.last_stats().models_drawn, r.culled = renderer.last_stats().models_culled;
  r.triangles = renderer.last_stats().triangles;
  return r;
}

// The floor: the same meshes and matrices drawn with raw GL calls in one loop, no engine in
// between. Needs a current context; every case's groups hang flat under the root (a group's own
// static transforms are its world matrix), which flat() checks.
class BareDrawer {
 public:
  struct Item {
    glm::mat4 world;
    std::size_t mesh;
  };

  static bool flat(const cg::scene::Scene& scene) {
    for (const auto& g : scene.groups) {
      if (g.parent > 0 || (g.parent == 0 && !scene.groups[0].transforms.empty())) return false;
      for (const auto& t : g.transforms)
        if (std::holds_alternative<cg::scene::TimedRotate>(t.op) ||
            std::holds_alternative<cg::scene::TimedTranslate>(t.op))
          return false;
    }
    return true;
  }

  explicit BareDrawer(const cg::scene::Scene& scene) {
    for (const auto& m : scene.meshes) buffers_.push_back(upload(m.mesh.vertices, m.mesh.indices));
    for (const auto& g : scene.groups) {
      glm::mat4 m(1.0f);
      for (const auto& t : g.transforms)
        if (const auto* tr = std::get_if<cg::scene::Translate>(&t.op)) m = glm::translate(m, tr->offset);
        else if (const auto* sc = std::get_if<cg::scene::Scale>(&t.op)) m = glm::scale(m, sc->factors);
        else if (const auto* ro = std::get_if<cg::scene::Rotate>(&t.op))
          m = glm::rotate(m, glm::radians(ro->angle_degrees), ro->axis);
      for (const auto& model : g.models) {
        items_.push_back({m, model.mesh});
        triangles_ += scene.meshes[model.mesh].mesh.triangle_count();
      }
    }
  }

  // A new mesh: the meshes of `items` moved into world space (normals by the inverse transpose)
  // and joined into one buffer pair; the item that draws it, in one draw call.
  Item merge(const cg::scene::Scene& scene, const std::vector<Item>& items) {
    std::vector<cg::Vertex> vertices;
    std::vector<std::uint32_t> indices;
    for (const Item& item : items) {
      const cg::Mesh& mesh = scene.meshes[item.mesh].mesh;
      const auto base = static_cast<std::uint32_t>(vertices.size());
      const glm::mat3 normals = glm::transpose(glm::inverse(glm::mat3(item.world)));
      for (cg::Vertex v : mesh.vertices) {
        v.position = glm::vec3(item.world * glm::vec4(v.position, 1.0f));
        v.normal = normals * v.normal;
        vertices.push_back(v);
      }
      for (std::uint32_t i : mesh.indices) indices.push_back(base + i);
    }
    buffers_.push_back(upload(vertices, indices));
    return {glm::mat4(1.0f), buffers_.size() - 1};
  }

  const std::vector<Item>& items() const { return items_; }
  std::size_t triangles() const { return triangles_; }

  // One frame of `items`, finished. Sets all the state it needs, so that it can alternate with
  // the engine's frames in one context.
  void draw(const cg::render::ViewSetup& view, const std::vector<Item>& items) const {
    glViewport(0, 0, view.width, view.height);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);  // the same vertex arrays the engine feeds
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(view.projection));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(view.view));
    const float dir[4] = {0.4f, 1.0f, 0.6f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    std::size_t bound = static_cast<std::size_t>(-1);
    for (const auto& [m, mesh] : items) {
      glLoadMatrixf(glm::value_ptr(view.view * m));
      if (mesh != bound) {
        glBindBuffer(GL_ARRAY_BUFFER, buffers_[mesh].vbo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[mesh].ibo);
        glVertexPointer(3, GL_FLOAT, sizeof(cg::Vertex), nullptr);
        glNormalPointer(GL_FLOAT, sizeof(cg::Vertex), reinterpret_cast<const void*>(12));
        glTexCoordPointer(2, GL_FLOAT, sizeof(cg::Vertex), reinterpret_cast<const void*>(24));
        bound = mesh;
      }
      glDrawElements(GL_TRIANGLES, buffers_[mesh].count, GL_UNSIGNED_INT, nullptr);
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glFinish();
  }

 private:
  struct Buffers {
    GLuint vbo, ibo;
    GLsizei count;
  };
  static Buffers upload(const std::vector<cg::Vertex>& vertices, const std::vector<std::uint32_t>& indices) {
    Buffers b{};
    glGenBuffers(1, &b.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(cg::Vertex)), vertices.data(),
                 GL_STATIC_DRAW);
    glGenBuffers(1, &b.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                 indices.data(), GL_STATIC_DRAW);
    b.count = static_cast<GLsizei>(indices.size());
    return b;
  }

  std::vector<Buffers> buffers_;
  std::vector<Item> items_;
  std::size_t triangles_ = 0;
};

Result run_bare(const std::string& scene_path, int frames) {
  Result r;
  const auto t0 = Clock::now();
  const cg::scene::Scene scene = cg::scene::load_scene(scene_path);
  auto context = cg::platform::make_headless_context(kSize, kSize);
  const BareDrawer bare(scene);
  r.triangles = bare.triangles();
  r.drawn = bare.items().size();
  const auto view = cg::render::view_from_camera(scene.camera, kSize, kSize);
  bare.draw(view, bare.items());
  r.load_s = seconds_since(t0);
  std::vector<double> times;
  for (int i = 0; i < frames; ++i) {
    const auto t = Clock::now();
    bare.draw(view, bare.items());
    times.push_back(seconds_since(t) * 1000);
  }
  r.frame_ms = median(times);
  return r;
}

// Through the engine, frames in turn with frustum culling on and off; where the scene is flat,
// also the engine with the camera moved away from everything (culling on: the per-model work and
// the clear, nothing drawn), the bare program drawing only what the engine's culling keeps, the
// same merged into one world-space buffer (one draw call), and the bare program drawing nothing
// (clear and finish: an empty frame). One round: all in turn, the same t; every ratio is over the
// round's full engine frame (culling off).
Result run_culling(const std::string& scene_path, int rounds) {
  Result r;
  const auto t0 = Clock::now();
  const cg::scene::Scene scene = cg::scene::load_scene(scene_path);
  auto context = cg::platform::make_headless_context(kSize, kSize);
  cg::render::Renderer renderer(scene);
  cg::anim::Animator animator(scene);
  cg::anim::Frame frame;
  cg::render::RenderOptions on, off;
  off.frustum_culling = false;
  const auto view = cg::render::view_from_camera(scene.camera, kSize, kSize);
  cg::scene::Camera away_camera = scene.camera;
  const glm::vec3 up_and_away(0.0f, 4.0f * away_camera.far_plane + 1000.0f, 0.0f);
  away_camera.position += up_and_away, away_camera.look_at += up_and_away;
  const auto away = cg::render::view_from_camera(away_camera, kSize, kSize);
  cg::render::FrameStats stats;
  // As HeadlessRenderer::draw_only does it.
  auto engine = [&](double t, const cg::render::ViewSetup& v, const cg::render::RenderOptions& o) {
    const auto t1 = Clock::now();
    animator.evaluate(t, frame);
    stats = renderer.draw(frame, v, o);
    glFinish();
    return seconds_since(t1) * 1000;
  };
  std::unique_ptr<BareDrawer> bare;
  std::vector<BareDrawer::Item> kept, merged;
  const std::vector<BareDrawer::Item> nothing;
  auto bare_frame = [&](const std::vector<BareDrawer::Item>& items) {
    const auto t1 = Clock::now();
    bare->draw(view, items);
    return seconds_since(t1) * 1000;
  };
  engine(0.0, view, on);
  engine(0.0, view, off);
  if (BareDrawer::flat(scene)) {
    bare = std::make_unique<BareDrawer>(scene);
    r.flat = 1;
    const cg::cull::Frustum frustum(view.projection * view.view);
    for (const BareDrawer::Item& item : bare->items())
      if (!frustum.outside(cg::cull::bounding_sphere(scene.meshes[item.mesh].mesh), item.world)) kept.push_back(item);
    r.bare_drawn = kept.size();
    merged.push_back(bare->merge(scene, kept));
    engine(0.0, away, on);
    r.away_drawn = stats.models_drawn;
    bare_frame(kept);
    bare_frame(merged);
    bare_frame(nothing);
  }
  r.load_s = seconds_since(t0);
  std::vector<double> with, without, away_ms, kept_ms, merged_ms, empty_ms;
  std::vector<double> on_off, away_off, kept_off, merged_off, empty_off, on_kept;
  for (int i = 0; i < rounds; ++i) {
    const double t = 0.04 * i;
    with.push_back(engine(t, view, on));
    r.drawn = stats.models_drawn, r.culled = stats.models_culled, r.triangles = stats.triangles;
    without.push_back(engine(t, view, off));
    on_off.push_back(with.back() / without.back());
    if (!bare) continue;
    away_ms.push_back(engine(t, away, on));
    kept_ms.push_back(bare_frame(kept));
    merged_ms.push_back(bare_frame(merged));
    empty_ms.push_back(bare_frame(nothing));
    away_off.push_back(away_ms.back() / without.back());
    kept_off.push_back(kept_ms.back() / without.back());
    merged_off.push_back(merged_ms.back() / without.back());
    empty_off.push_back(empty_ms.back() / without.back());
    on_kept.push_back(with.back() / kept_ms.back());
  }
  r.culled_ms = median(with);
  r.frame_ms = median(without);
  r.on_off = spread_of(on_off);
  if (bare) {
    r.away_ms = median(away_ms), r.kept_ms = median(kept_ms), r.merged_ms = median(merged_ms);
    r.empty_ms = median(empty_ms);
    r.away_off = spread_of(away_off), r.kept_off = spread_of(kept_off), r.merged_off = spread_of(merged_off);
    r.empty_off = spread_of(empty_off);
    r.on_kept = spread_of(on_kept);
  }
  return r;
}

// The fields a child's RESULT line carries, in its order: every number, then every count.
std::vector<double*> numbers(Result& r) {
  std::vector<double*> v = {&r.load_s,  &r.frame_ms, &r.peak_mib,  &r.culled_ms,
                            &r.away_ms, &r.kept_ms,  &r.merged_ms, &r.empty_ms};
  for (Spread* s : {&r.on_off, &r.away_off, &r.kept_off, &r.merged_off, &r.empty_off, &r.on_kept})
    v.insert(v.end(), {&s->median, &s->lo, &s->hi});
  return v;
}
std::vector<std::size_t*> counts(Result& r) {
  return {&r.triangles, &r.drawn, &r.culled, &r.flat, &r.away_drawn, &r.bare_drawn};
}

// A child's run: one RESULT line on stdout.
int run_case(const std::string& name, const std::string& mode, const std::string& source_dir,
             const std::string& build_dir) {
  std::string dir, scene;
  if (name == "demo") {
    dir = build_dir + "/examples";
    scene = source_dir + "/examples/solar.xml";
    if (!fs::exists(dir + "/planet.3d")) {
      std::printf("SKIP build the example models first\n");
      return 0;
    }
    fs::current_path(dir);  // the demo's models resolve through the working directory
  } else {
    dir = scratch();
    scene = prepare(name, dir, source_dir);
  }
  const int frames = mode == "culling" ? culling_rounds(name) : frames_for(name);
  const Result r = mode == "bare"      ? run_bare(scene, frames)
                   : mode == "culling" ? run_culling(scene, frames)
                   : mode == "culled"  ? run_culled(scene, 5 * frames)
                                       : run_engine(scene, frames);
  Result out = r;
  out.peak_mib = peak_rss_mib();
  std::printf("RESULT");
  for (const double* x : numbers(out)) std::printf(" %.6g", *x);
  for (const std::size_t* n : counts(out)) std::printf(" %zu", *n);
  std::printf("\n");
  if (name != "demo") fs::remove_all(dir);
  return 0;
}

// Runs `exe CASE MODE` in a child process and parses its RESULT line; false when it skipped.
bool child(const char* exe, const std::string& name, const std::string& mode, Result& r) {
  const std::string command = std::string(exe) + " " + name + " " + mode;
  std::FILE* p = popen(command.c_str(), "r");
  if (!p) return false;
  char line[512];
  bool ok = false;
  while (std::fgets(line, sizeof line, p))
    if (std::strncmp(line, "RESULT ", 7) == 0) {
      std::istringstream in(line + 7);
      for (double* x : numbers(r)) in >> *x;
      for (std::size_t* n : counts(r)) in >> *n;
      ok = !in.fail();
    }
  pclose(p);
  return ok;
}

std::string text(const Spread& s) {
  char buf[64];
  // Three digits for small ratios (an empty frame's), two otherwise.
  std::snprintf(buf, sizeof buf, s.median < 0.1 ? "%.3f (%.3f-%.3f)" : "%.2f (%.2f-%.2f)", s.median, s.lo, s.hi);
  return buf;
}

std::string spread(const std::vector<double>& v) { return text(spread_of(v)); }

// A ratio cell with the frame time it stands for.
std::string cell(const Spread& s, double ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "; %.1f ms", ms);
  return text(s) + buf;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string source_dir = CG_BENCH_SOURCE_DIR, build_dir = CG_BENCH_BINARY_DIR;
  if (argc == 3) return run_case(argv[1], argv[2], source_dir, build_dir);
  const int rounds = argc == 2 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::string load_before = cg::bench::load_average();

  std::printf("Engine (frustum culling off) against bare, %dx%d through OSMesa, %d pairs in turn; frame "
              "ms: each process's median frame, then the median over the processes.\n\n",
              kSize, kSize, rounds);
  std::printf("| case | triangles | models | engine frame ms | bare frame ms | engine / bare (median, min-max) | "
              "engine load s | bare load s | engine peak MiB | bare peak MiB |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  for (const char* name : {"teapot100", "tri4m", "models5000", "belt100k"}) {
    std::vector<double> ratio, ef, bf, el, bl, ep, bp;
    Result e, b;
    for (int r = 0; r < rounds; ++r) {
      if (!child(argv[0], name, "engine", e) || !child(argv[0], name, "bare", b)) break;
      ratio.push_back(e.frame_ms / b.frame_ms);
      ef.push_back(e.frame_ms), bf.push_back(b.frame_ms), el.push_back(e.load_s), bl.push_back(b.load_s);
      ep.push_back(e.peak_mib), bp.push_back(b.peak_mib);
    }
    if (ratio.empty()) continue;
    std::printf("| %s | %zu | %zu | %.1f | %.1f | %s | %.2f | %.2f | %.0f | %.0f |\n", name, e.triangles, e.drawn,
                median(ef), median(bf), spread(ratio).c_str(), median(el), median(bl), median(ep), median(bp));
    std::fflush(stdout);
  }

  std::printf("\nFrustum culling, one engine process a case, %s. In each round, in turn at the same t: the "
              "engine with culling on, then off (the full frame); for the flat scenes then the engine with the "
              "camera moved away from everything (culling on: its per-model work and the clear, nothing drawn), "
              "the bare program drawing only the models the engine's culling keeps (the best culling can give "
              "with a draw call a model), the same models moved into world space and merged into one buffer "
              "drawn in one call (what merging static models could give), and the bare program drawing nothing "
              "(clear and finish: the empty frame). Every ratio is over the same round's full engine frame: median of the rounds (min-max); "
              "ms: median frame.\n\n",
              "frames 800x800 through OSMesa");
  std::printf("| case | rounds | models drawn / culled | full frame ms | culling on / full | nothing in view / full | "
              "bare, kept models / full | bare, kept merged / full | empty frame / full | culling on / bare kept "
              "|\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const char* name : {"belt100k", "demo", "models5000"}) {
    Result c;
    if (!child(argv[0], name, "culling", c)) {
      std::printf("| %s | skipped: build the example models first | | | | | | | | |\n", name);
      continue;
    }
    std::string away = "not flat: not run", kept = away, merged = away, empty = away, over = away;
    if (c.flat) {
      away = cell(c.away_off, c.away_ms) + (c.away_drawn ? " (" + std::to_string(c.away_drawn) + " drawn)" : "");
      kept = cell(c.kept_off, c.kept_ms) + " (" + std::to_string(c.bare_drawn) + " drawn)";
      merged = cell(c.merged_off, c.merged_ms);
      empty = cell(c.empty_off, c.empty_ms);
      over = text(c.on_kept);
    }
    std::printf("| %s | %d | %zu / %zu | %.1f | %s | %s | %s | %s | %s | %s |\n", name, culling_rounds(name),
                c.drawn, c.culled, c.frame_ms, cell(c.on_off, c.culled_ms).c_str(), away.c_str(), kept.c_str(),
                merged.c_str(), empty.c_str(), over.c_str());
    std::fflush(stdout);
  }
  std::printf("\nload average %s before, %s after; %s\n", load_before.c_str(), cg::bench::load_average().c_str(),
              cg::bench::machine().c_str());
  return 0;
}
