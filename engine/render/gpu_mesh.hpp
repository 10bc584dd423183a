#pragma once
// One mesh in GPU buffers: interleaved cg::Vertex data, plus an index buffer when the mesh is
// indexed. Needs a current GL context for its whole life.
#include <cstdint>

#include "cg/mesh.hpp"
#include "render/gl.hpp"

namespace cg::render {

class GpuMesh {
 public:
  explicit GpuMesh(const Mesh& mesh);
  ~GpuMesh();
  GpuMesh(GpuMesh&& other) noexcept;
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  GpuMesh& operator=(GpuMesh&&) = delete;

  // Binds the buffers and the vertex/normal/texcoord arrays this mesh has.
  void bind() const;
  // Draws the bound mesh: glDrawElements when indexed, glDrawArrays otherwise.
  void draw() const;
  unsigned attributes() const { return attributes_; }
  std::size_t triangle_count() const { return count_ / 3; }

 private:
  GLuint vertex_buffer_ = 0;
  GLuint index_buffer_ = 0;  // 0 when not indexed
  GLsizei count_ = 0;        // indices, or vertices when not indexed
  unsigned attributes_ = 0;
};

}  // namespace cg::render
