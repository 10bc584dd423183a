#pragma once
// The course's fixed-function material: the one definition of its parameters and defaults, which
// the scene (scene::Material), the renderer, the glTF export and the importers share.
#include <glm/glm.hpp>

namespace cg {

// glMaterial's parameters: colours in [0, 1], shininess 0..128 (the staff's defaults).
struct SurfaceMaterial {
  glm::vec3 diffuse{200.0f / 255.0f};
  glm::vec3 ambient{50.0f / 255.0f};
  glm::vec3 specular{0.0f};
  glm::vec3 emissive{0.0f};
  float shininess = 0.0f;

  bool operator==(const SurfaceMaterial&) const = default;
};

// The material as model files outside the project carry it (glTF export and import map it to and
// from metallic-roughness: cg/gltf.hpp).
struct FixedMaterial : SurfaceMaterial {
  // false: the scene gave no colour (the engine draws such a model white when unlit).
  bool colour_given = true;

  bool operator==(const FixedMaterial&) const = default;
};

// The colour the engine draws a model in when the scene has no lights (phases 1-3): white, as the
// staff's engine draws, unless the model names a colour and is drawn without a texture. The
// renderer draws with it and the glTF export writes it.
inline glm::vec3 unlit_colour(const SurfaceMaterial& m, bool colour_given, bool textured) {
  return textured || !colour_given ? glm::vec3(1.0f) : m.diffuse;
}

}  // namespace cg
