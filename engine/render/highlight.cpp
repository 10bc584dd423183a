#include "render/highlight.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "render/gl.hpp"
#include "render/model_pass.hpp"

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
  draw_item_meshes(renderer, frame, view.view, items, nullptr);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_POLYGON_OFFSET_LINE);
  glPolygonMode(GL_FRONT_AND_BACK, options.wireframe ? GL_LINE : GL_FILL);
  glLoadMatrixf(glm::value_ptr(view.view));
}

}  // namespace cg::render
