#include "render/renderer.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "cg/fixed_material.hpp"
#include "render/model_pass.hpp"

namespace cg::render {

namespace {

// Axes are drawn this far each way from the origin, as the staff engine's are.
constexpr float kAxisLength = 100.0f;

void set_material(GLenum what, const glm::vec3& colour) {
  const float rgba[4] = {colour.r, colour.g, colour.b, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, what, rgba);
}

void set_lit_material(const scene::Material& m) {
  set_material(GL_AMBIENT, m.ambient);
  set_material(GL_DIFFUSE, m.diffuse);
  set_material(GL_SPECULAR, m.specular);
  set_material(GL_EMISSION, m.emissive);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
}

// Leaves GL as the other passes expect it after the models: no buffers bound, no arrays, no
// texture, no lighting.
void end_model_pass() {
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_LIGHTING);
}

}  // namespace

Renderer::Renderer(const scene::Scene& scene) : scene_(scene) {
  meshes_.reserve(scene.meshes.size());
  for (const scene::MeshAsset& m : scene.meshes) meshes_.emplace_back(m.mesh);
  mesh_spheres_.reserve(scene.meshes.size());
  for (const scene::MeshAsset& m : scene.meshes) mesh_spheres_.push_back(cull::bounding_sphere(m.mesh));
  textures_.reserve(scene.textures.size());
  for (const scene::TextureAsset& t : scene.textures) textures_.emplace_back(t.image);
  GLint max_lights = 8;
  glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
  max_lights_ = max_lights;
  if (static_cast<int>(scene.lights.size()) > max_lights_)
    warnings_.push_back(scene.lights[static_cast<std::size_t>(max_lights_)].where.str() +
                        ": warning: only the first " + std::to_string(max_lights_) +
                        " lights are used (the fixed-function pipeline's limit)");
}

FrameStats Renderer::draw(const anim::Frame& frame, const ViewSetup& view,
                          const RenderOptions& options) {
  glViewport(view.x, view.y, view.width, view.height);
  // The clear, too, stays inside the viewport: the rest of the window is not the view's.
  glScissor(view.x, view.y, view.width, view.height);
  glEnable(GL_SCISSOR_TEST);
  glClearColor(options.background.r, options.background.g, options.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  set_raster_state(options);

  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(glm::value_ptr(view.projection));
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(glm::value_ptr(view.view));

  const bool lit = options.lighting && !scene_.lights.empty();
  set_up_lights(lit, options.lights_off);  // light positions are given in world space: modelview = view here
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  if (options.axes) draw_axes();
  if (options.curves) draw_paths(frame, view.view);
  const FrameStats stats = draw_models(frame, view, options, lit);
  glDisable(GL_SCISSOR_TEST);
  return stats;
}

void Renderer::set_up_lights(bool lit, std::uint32_t lights_off) {
  for (int i = 0; i < max_lights_; ++i) glDisable(static_cast<GLenum>(GL_LIGHT0 + i));
  if (!lit) return;
  // The staff's phase-4 notes: a global ambient of 1 so that material ambient shows without a
  // light ambient term. Normals are renormalised after the modelview (non-uniform scales too).
  const float global_ambient[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
  glEnable(GL_NORMALIZE);
  const int count = std::min(static_cast<int>(scene_.lights.size()), max_lights_);
  for (int i = 0; i < count; ++i) {
    if (i < 32 && (lights_off >> i) & 1u) continue;
    const scene::Light& light = scene_.lights[static_cast<std::size_t>(i)];
    const auto id = static_cast<GLenum>(GL_LIGHT0 + i);
    const float black[4] = {0, 0, 0, 1};
    const float diffuse[4] = {light.diffuse.r, light.diffuse.g, light.diffuse.b, 1};
    const float specular[4] = {light.specular.r, light.specular.g, light.specular.b, 1};
    glLightfv(id, GL_AMBIENT, black);
    glLightfv(id, GL_DIFFUSE, diffuse);
    glLightfv(id, GL_SPECULAR, specular);
    float position[4];
    if (light.type == scene::LightType::kDirectional) {
      position[0] = light.direction.x, position[1] = light.direction.y, position[2] = light.direction.z;
      position[3] = 0.0f;
    } else {
      position[0] = light.position.x, position[1] = light.position.y, position[2] = light.position.z;
      position[3] = 1.0f;
    }
    glLightfv(id, GL_POSITION, position);
    if (light.type == scene::LightType::kSpot) {
      const float direction[3] = {light.direction.x, light.direction.y, light.direction.z};
      glLightfv(id, GL_SPOT_DIRECTION, direction);
      glLightf(id, GL_SPOT_CUTOFF, light.cutoff_degrees);
      glLightf(id, GL_SPOT_EXPONENT, 0.0f);
    } else {
      glLightf(id, GL_SPOT_CUTOFF, 180.0f);
    }
    glEnable(id);
  }
}

void Renderer::draw_axes() const {
  glBegin(GL_LINES);
  glColor3f(1, 0, 0), glVertex3f(-kAxisLength, 0, 0), glVertex3f(kAxisLength, 0, 0);
  glColor3f(0, 1, 0), glVertex3f(0, -kAxisLength, 0), glVertex3f(0, kAxisLength, 0);
  glColor3f(0, 0, 1), glVertex3f(0, 0, -kAxisLength), glVertex3f(0, 0, kAxisLength);
  glEnd();
}

void Renderer::draw_paths(const anim::Frame& frame, const glm::mat4& view) {
  glColor3f(1, 1, 1);
  for (const anim::PathInstance& p : frame.paths) {
    auto it = path_lines_.find(p.path);
    if (it == path_lines_.end()) it = path_lines_.emplace(p.path, anim::path_polyline(*p.path)).first;
    glLoadMatrixf(glm::value_ptr(view * p.world));
    glBegin(GL_LINE_LOOP);
    for (const glm::vec3& q : it->second) glVertex3f(q.x, q.y, q.z);
    glEnd();
  }
  glLoadMatrixf(glm::value_ptr(view));
}

void Renderer::mark_visible(const anim::Frame& frame, const cull::Frustum& frustum) {
  const std::size_t n = frame.items.size();
  if (!tree_ || tree_items_ != n) {
    // The first frame (of this scene: every frame is) names the models that never move; their
    // world spheres hold for every later frame.
    std::vector<cull::TreeEntry> entries;
    for (std::size_t i = 0; i < n; ++i)
      if (!frame.items[i].moves)
        entries.push_back({static_cast<std::uint32_t>(i), cull::transformed(mesh_spheres_[frame.items[i].mesh],
                                                                            frame.items[i].world)});
    tree_ = std::make_unique<cull::SphereTree>(std::move(entries));
    tree_items_ = n;
    tested_alone_.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (!tree_->held(static_cast<std::uint32_t>(i))) tested_alone_.push_back(static_cast<std::uint32_t>(i));
  }
  visible_.assign(n / 64 + 1, 0);
  tree_->visible(frustum, visible_);
  for (std::uint32_t i : tested_alone_) {
    const anim::DrawItem& item = frame.items[i];
    if (!frustum.outside(mesh_spheres_[item.mesh], item.world)) cull::set_mark(visible_, i);
  }
}

void Renderer::collect_visible(const anim::Frame& frame, const cull::Frustum& frustum) {
  mark_visible(frame, frustum);
  drawn_.clear();
  for (std::size_t word = 0; word < visible_.size(); ++word)
    for (std::uint64_t bits = visible_[word]; bits != 0; bits &= bits - 1)
      drawn_.push_back(static_cast<std::uint32_t>(64 * word + static_cast<std::size_t>(__builtin_ctzll(bits))));
}

FrameStats Renderer::draw_models(const anim::Frame& frame, const ViewSetup& view_setup,
                                 const RenderOptions& options, bool lit) {
  FrameStats stats;
  const glm::mat4& view = view_setup.view;
  if (lit) glEnable(GL_LIGHTING);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  // State changes are the per-model cost: set material, colour and texture only when they differ
  // from the previous model's (models sharing a mesh usually share those too).
  const GpuMesh* bound = nullptr;
  const scene::Material* last_material = nullptr;
  glm::vec3 last_colour(-1.0f);
  int last_texture = -2;
  auto draw_item = [&](const anim::DrawItem& item) {
    const scene::Material& m = *item.material;
    const bool textured = options.textures && item.texture >= 0;
    if (lit) {
      if (!last_material || !(m == *last_material)) set_lit_material(m), last_material = &m;
    } else {
      const glm::vec3 c = unlit_colour(m, item.model->has_color, textured);
      if (c != last_colour) glColor3f(c.r, c.g, c.b), last_colour = c;
    }
    const int texture = textured ? item.texture : -1;
    if (texture != last_texture) {
      if (texture >= 0) {
        glEnable(GL_TEXTURE_2D);
        textures_[static_cast<std::size_t>(texture)].bind(options.mipmaps);
      } else {
        glDisable(GL_TEXTURE_2D);
      }
      last_texture = texture;
    }
    glLoadMatrixf(glm::value_ptr(view * item.world));
    const GpuMesh& mesh = meshes_[item.mesh];
    if (&mesh != bound) mesh.bind(), bound = &mesh;
    mesh.draw();
    ++stats.models_drawn, ++stats.draw_calls;
    stats.triangles += mesh.triangle_count();
  };
  // Draws frame.items[order(k)] for k in [0, count). A model's item and material are far apart
  // in memory and, after a draw call, out of the cache: they are fetched a model or two ahead.
  auto draw_in_turn = [&](std::size_t count, auto order) {
    for (std::size_t k = 0; k < count; ++k) {
      if (k + 2 < count) __builtin_prefetch(&frame.items[order(k + 2)]);
      if (k + 1 < count) __builtin_prefetch(frame.items[order(k + 1)].material);
      draw_item(frame.items[order(k)]);
    }
  };
  if (options.frustum_culling) {
    collect_visible(frame, cull::Frustum(view_setup.projection * view));
    draw_in_turn(drawn_.size(), [&](std::size_t k) { return drawn_[k]; });
    stats.models_culled = frame.items.size() - stats.models_drawn;
  } else {
    draw_in_turn(frame.items.size(), [](std::size_t k) { return k; });
  }
  end_model_pass();
  return stats;
}

}  // namespace cg::render
