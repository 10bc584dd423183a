#pragma once
// A scene as plain data: what a scene file says, with every node's file and line, and the model
// and texture files it names already loaded (each distinct file once). No GL here.
//
// Invariants of a loaded Scene:
//  - groups are in document pre-order: groups[i].parent < i, and groups[0] is the root
//    (parent -1). A file with several top-level groups (the old dialect) gets a synthetic root.
//  - every Model::mesh indexes meshes; every Model::texture is -1 or indexes textures.
//  - transforms of a group are in document order; each applies after the previous one,
//    as glTranslate/glRotate/glScale calls would.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "cg/error.hpp"
#include "cg/fixed_material.hpp"
#include "cg/image.hpp"
#include "cg/mesh.hpp"

namespace cg::scene {

struct Window {
  int width = 800;  // the 2021/22 staff engine's size, used when the file has no <window>
  int height = 800;
  bool from_file = false;
};

struct Camera {
  glm::vec3 position{10.0f, 10.0f, 10.0f};
  glm::vec3 look_at{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_degrees = 60.0f;
  float near_plane = 1.0f;
  float far_plane = 1000.0f;
  bool from_file = false;  // false: the loader framed the whole scene (see frame_scene)
};

enum class LightType { kPoint, kDirectional, kSpot };

struct Light {
  LightType type = LightType::kPoint;
  glm::vec3 position{0.0f};                // point and spot
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // directional: towards the light; spot: where it shines
  float cutoff_degrees = 180.0f;           // spot only, (0, 90]
  glm::vec3 diffuse{1.0f};                 // white unless the file says otherwise (old dialect)
  glm::vec3 specular{1.0f};
  SourcePos where;
};

// Colours in [0, 1] (files give 0..255). Defaults are the staff's (cg/fixed_material.hpp).
using Material = cg::SurfaceMaterial;

struct Translate {
  glm::vec3 offset{0.0f};
};
struct Rotate {
  float angle_degrees = 0.0f;
  glm::vec3 axis{0.0f, 1.0f, 0.0f};
};
struct Scale {
  glm::vec3 factors{1.0f};
};
// 360 degrees about `axis` every `period` seconds.
struct TimedRotate {
  double period = 1.0;
  glm::vec3 axis{0.0f, 1.0f, 0.0f};
};
// A closed Catmull-Rom loop through `points` (>= 4), one lap every `period` seconds.
struct TimedTranslate {
  double period = 1.0;
  bool align = false;
  std::vector<glm::vec3> points;
};

struct Transform {
  std::variant<Translate, Rotate, Scale, TimedRotate, TimedTranslate> op;
  SourcePos where;
};

struct Model {
  std::size_t mesh = 0;  // index into Scene::meshes
  int texture = -1;      // index into Scene::textures, -1 for none
  Material material;
  bool has_color = false;  // false: the staff's default material
  std::string file;        // as written in the scene file
  SourcePos where;
};

struct Group {
  int parent = -1;
  std::vector<Transform> transforms;
  std::vector<Model> models;
  SourcePos where;
};

struct MeshAsset {
  std::string path;  // the file actually read
  Mesh mesh;
  Bounds bounds;
};

struct TextureAsset {
  std::string path;
  Image image;
};

enum class Dialect { kWorld, kOldScene };

struct LoadOptions {
  // false: model and texture files are only resolved (must exist), not read; meshes hold empty
  // meshes. For tools and tests that look at structure only.
  bool read_assets = true;
  // true: every assumption the loader makes to read a file as course engines read it (an atof
  // reading of a number, a default for what is missing, a value clamped, a tag mended) is an
  // error instead of a warning (docs/scene-format.md).
  bool strict = false;
  // The layout of every model file told by content (ours and OBJ with their headers excepted):
  // a name from cg::model_layout_help(); empty: told by content. A <model layout="..."> wins.
  std::string model_layout{};
};

struct Scene {
  std::string file;  // the scene file as given
  Dialect dialect = Dialect::kWorld;
  Window window;
  Camera camera;
  std::vector<Light> lights;
  std::vector<Group> groups;
  std::vector<MeshAsset> meshes;
  std::vector<TextureAsset> textures;
  std::vector<std::string> warnings;  // each "file:line: warning: ..."
  LoadOptions options;                // how it was read: a reload reads it the same way
};


// The largest scene file read: far beyond any scene a person or a script writes (the 10 000-group
// benchmark scene takes 2 MiB), small enough that a wrong file fails at once.
inline constexpr std::uint64_t kMaxSceneFileBytes = std::uint64_t{64} << 20;

// Reads a scene file of any dialect (docs/scene-format.md): a regular file of at most
// kMaxSceneFileBytes (cg::read_file). Throws UserError `file:line: ...`. Keeps no state between
// calls, so a viewer may reload the same file as often as it likes.
Scene load_scene(const std::string& path, const LoadOptions& options = {});
// The same from text in memory; `path` names it in messages and anchors relative asset paths.
Scene parse_scene(const std::string& text, const std::string& path, const LoadOptions& options = {});

}  // namespace cg::scene
