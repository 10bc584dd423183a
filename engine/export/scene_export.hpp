#pragma once
// A Scene (with its animation) as a glTF 2.0 document: no GL (docs/formats.md, "glTF export").
//
//  - nodes mirror the groups; a group's transforms become a chain of nodes in document order:
//    runs of static transforms merged while one TRS can hold them (a rotation after a non-uniform
//    scale starts a new node), and one node per timed transform, animated;
//  - one set of vertex data per distinct model file, shared by one glTF mesh per material that
//    file is drawn with; materials as in cg/gltf.hpp (unlit when the scene has no lights, as the
//    engine draws it); textures embedded, with the engine's sampler settings;
//  - the scene's camera as a perspective camera node; lights as KHR_lights_punctual nodes;
//  - every timed transform as animation channels (export/channels.hpp), in one of two layouts:
//    kCycle, one animation over the common cycle (export/cycle.hpp), what single-animation players
//    (Blender, assimp) play; kLoops, one animation per distinct period, one period long, that a
//    player loops on its own: exact at any time, and far smaller when the periods are many. (A
//    loop spans as many laps of its period as keep its float length from drifting: cycle.hpp.)
//    Either way, motions of one period are keyed at the same times and share one time accessor.
#include <string>
#include <vector>

#include "cg/gltf.hpp"
#include "scene/scene.hpp"

namespace cg::gltf_export {

enum class AnimationLayout { kCycle, kLoops };

struct ExportOptions {
  AnimationLayout layout = AnimationLayout::kCycle;
  bool cubic_translations = false;  // CUBICSPLINE path keys (export/channels.hpp), on request
  double cycle = 0.0;              // kCycle: seconds; 0: the scene's common cycle (export/cycle.hpp)
  double max_common_cycle = 3600;  // the longest common cycle taken as "reasonable"
  double position_tolerance = 1e-4;
  double angle_tolerance_degrees = 0.02;
  gltf::PathVet vet_output;        // called with every file to be written, before any is (gltf.hpp)
};

struct ExportSummary {
  std::size_t nodes = 0, meshes = 0, materials = 0, textures = 0, lights = 0, cameras = 0;
  std::size_t animations = 0, channels = 0, keys = 0;
  double shortest_period = 0.0, longest_period = 0.0;
  double cycle = 0.0;             // the common cycle (or, when there is none, the longest period)
  double loop_drift_laps = 0.0;   // kLoops: the most any loop drifts from the engine in an hour, in laps
  bool seamless = true;           // every motion's period divides the cycle
  std::string cycle_note;         // why not, when not
  double worst_position_error = 0.0;   // in the units of the node it moves
  double worst_relative_position_error = 0.0;  // that error over its path's extent
  double worst_angle_error_degrees = 0.0;
  std::size_t translation_channels = 0;
  std::vector<std::string> warnings;   // e.g. models with no triangles, left out
  std::vector<std::string> files;      // write_scene only: the files written, main first
};

// Builds the document. Throws UserError for what glTF cannot hold.
gltf::Document build_document(const scene::Scene& scene, const ExportOptions& options, ExportSummary& summary);

// Builds and writes it (".glb" or ".gltf", see cg::gltf::write_gltf).
ExportSummary write_scene(const scene::Scene& scene, const std::string& path, const ExportOptions& options);

}  // namespace cg::gltf_export
