#include "render/model_pass.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "render/gl.hpp"

namespace cg::render {

void set_raster_state(const RenderOptions& options) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  if (options.cull_back_faces) glEnable(GL_CULL_FACE);
  else glDisable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glPolygonMode(GL_FRONT_AND_BACK, options.wireframe ? GL_LINE : GL_FILL);
}

void draw_item_meshes(const Renderer& renderer, const anim::Frame& frame, const glm::mat4& view,
                      const std::vector<std::size_t>& items, const std::function<void(std::size_t)>& before) {
  glMatrixMode(GL_MODELVIEW);
  const GpuMesh* bound = nullptr;
  for (std::size_t i : items) {
    if (i >= frame.items.size()) continue;
    const anim::DrawItem& item = frame.items[i];
    if (before) before(i);
    glLoadMatrixf(glm::value_ptr(view * item.world));
    const GpuMesh& mesh = renderer.mesh(item.mesh);
    if (&mesh != bound) mesh.bind(), bound = &mesh;
    mesh.draw();
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

}  // namespace cg::render
