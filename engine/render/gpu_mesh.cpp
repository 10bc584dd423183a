#include "render/gpu_mesh.hpp"

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace cg::render {

namespace {
const void* offset(std::size_t bytes) { return reinterpret_cast<const void*>(bytes); }
}  // namespace

GpuMesh::GpuMesh(const Mesh& mesh) : attributes_(mesh.attributes) {
  // One draw call counts in GLsizei and sizes buffers in GLsizeiptr: refuse what they cannot say.
  const std::size_t count = mesh.indexed() ? mesh.indices.size() : mesh.vertices.size();
  if (count > static_cast<std::size_t>(std::numeric_limits<GLsizei>::max()))
    throw std::runtime_error("a mesh of " + std::to_string(count / 3) +
                             " triangles is more than one OpenGL draw call can address");
  glGenBuffers(1, &vertex_buffer_);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  if (mesh.indexed()) {
    glGenBuffers(1, &index_buffer_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    count_ = static_cast<GLsizei>(mesh.indices.size());
  } else {
    count_ = static_cast<GLsizei>(mesh.vertices.size());
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
}

GpuMesh::GpuMesh(GpuMesh&& other) noexcept
    : vertex_buffer_(other.vertex_buffer_), index_buffer_(other.index_buffer_),
      count_(other.count_), attributes_(other.attributes_) {
  other.vertex_buffer_ = other.index_buffer_ = 0;
}

GpuMesh::~GpuMesh() {
  if (vertex_buffer_) glDeleteBuffers(1, &vertex_buffer_);
  if (index_buffer_) glDeleteBuffers(1, &index_buffer_);
}

void GpuMesh::bind() const {
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(Vertex), offset(offsetof(Vertex, position)));
  if (attributes_ & kNormal) {
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, sizeof(Vertex), offset(offsetof(Vertex, normal)));
  } else {
    glDisableClientState(GL_NORMAL_ARRAY);
    glNormal3f(0.0f, 1.0f, 0.0f);
  }
  if (attributes_ & kTexCoord) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex), offset(offsetof(Vertex, uv)));
  } else {
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
}

void GpuMesh::draw() const {
  if (index_buffer_) glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
  else glDrawArrays(GL_TRIANGLES, 0, count_);
}

}  // namespace cg::render
