#include "render/highlight.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "render/gl.hpp"

namespace cg::render {

void draw_highlight(const Renderer& renderer, const anim::Frame& frame, const ViewSetup& view,
                    const RenderOptions& options, const std::vector<std::size_t>& items) {
  if (items.empty()) return;
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  if (options.cull_back_faces) glEnable(GL_CULL_FACE);
  else glDisable(GL_CULL_FACE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(-1.0f, -2.0f);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glColor3f(kHighlightColour.r, kHighlightColour.g, kHighlightColour.b);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(glm::value_ptr(view.projection));
  glMatrixMode(GL_MODELVIEW);
  const GpuMesh* bound = nullptr;
  for (std::size_t i : items) {
    if (i >= frame.items.size()) continue;
    const anim::DrawItem& item = frame.items[i];
    glLoadMatrixf(glm::value_ptr(view.view * item.world));
    const GpuMesh& mesh = renderer.mesh(item.mesh);
    if (&mesh != bound) mesh.bind(), bound = &mesh;
    mesh.draw();
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_POLYGON_OFFSET_LINE);
  glPolygonMode(GL_FRONT_AND_BACK, options.wireframe ? GL_LINE : GL_FILL);
  glLoadMatrixf(glm::value_ptr(view.view));
}

}  // namespace cg::render
