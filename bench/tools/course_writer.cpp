// course_writer: the baseline "typical course generator" for the generator benchmark. It builds
// the same mesh as `generator` (the project's own primitives) and writes it the way the course's
// generators do: std::ofstream and operator<<, default stream precision (6 significant digits:
// fewer bytes than the generator's exact text), one vertex a line ("x y z nx ny nz u v"), a
// count line first. '\n' ends lines, not std::endl (which many course projects use, and which
// would flush every line and make this baseline several times slower).
//
// Usage: course_writer [--indexed] sphere R SLICES STACKS FILE | box LENGTH DIVISIONS FILE
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "primitives/primitives.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
  const bool indexed = !a.empty() && a[0] == "--indexed";
  if (indexed) a.erase(a.begin());
  cg::Mesh mesh;
  if (a.size() == 5 && a[0] == "sphere")
    mesh = cg::primitives::sphere(std::stof(a[1]), std::stoi(a[2]), std::stoi(a[3]));
  else if (a.size() == 4 && a[0] == "box")
    mesh = cg::primitives::box(std::stof(a[1]), std::stoi(a[2]));
  else {
    std::cerr << "usage: course_writer [--indexed] sphere R SLICES STACKS FILE | box LENGTH DIVISIONS FILE\n";
    return 2;
  }
  std::ofstream file(a.back());
  auto vertex = [&](const cg::Vertex& v) {
    file << v.position.x << " " << v.position.y << " " << v.position.z << " " << v.normal.x << " "
         << v.normal.y << " " << v.normal.z << " " << v.uv.x << " " << v.uv.y << "\n";
  };
  if (indexed) {
    file << mesh.vertices.size() << "\n";
    for (const cg::Vertex& v : mesh.vertices) vertex(v);
    file << mesh.triangle_count() << "\n";
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
      file << mesh.indices[3 * t] << " " << mesh.indices[3 * t + 1] << " " << mesh.indices[3 * t + 2] << "\n";
  } else {
    file << mesh.triangle_count() * 3 << "\n";
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
      for (int c = 0; c < 3; ++c) vertex(mesh.corner(t, c));
  }
  return file.good() ? 0 : 1;
}
