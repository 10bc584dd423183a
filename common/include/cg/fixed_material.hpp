#pragma once
// The course's fixed-function material, as model files outside the project carry it (glTF
// export and import map it to and from metallic-roughness: cg/gltf.hpp).
#include <glm/glm.hpp>

namespace cg {

// Colours in [0, 1], shininess 0..128 (the staff's defaults).
struct FixedMaterial {
  glm::vec3 diffuse{200.0f / 255.0f};
  glm::vec3 ambient{50.0f / 255.0f};
  glm::vec3 specular{0.0f};
  glm::vec3 emissive{0.0f};
  float shininess = 0.0f;
  // false: the scene gave no colour (the engine draws such a model white when unlit).
  bool colour_given = true;

  bool operator==(const FixedMaterial&) const = default;
};

}  // namespace cg
