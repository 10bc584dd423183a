#pragma once
// Readers of the scene file's elements, one family per file: view.cpp (<window>, <camera>),
// lights.cpp, transforms.cpp, models.cpp. Each reads one element (names without case), warns
// about what it does not know through the LoadContext, and throws UserError at the offending
// line for what it cannot accept. The group tree itself is walked in loader.cpp.
#include <vector>

#include <tinyxml2.h>

#include "scene/asset_resolver.hpp"
#include "scene/load_context.hpp"
#include "scene/scene.hpp"

namespace cg::scene {

Window read_window(const tinyxml2::XMLElement& e, const LoadContext& ctx);
// Also rejects a degenerate camera: eye == lookAt, up zero or along the view, fov outside
// (0, 180), near <= 0, far <= near.
Camera read_camera(const tinyxml2::XMLElement& e, const LoadContext& ctx);

// Appends every <light> of a <lights> element.
void read_lights(const tinyxml2::XMLElement& e, const LoadContext& ctx, std::vector<Light>& out);

// True when `e` is <translate>, <rotate> or <scale> (read and appended to `out`); false for any
// other element, which the caller reports.
bool read_transform(const tinyxml2::XMLElement& e, const LoadContext& ctx, std::vector<Transform>& out);

// A <model>: its file (loaded through `assets`), texture and material, from <color>/<texture>
// children (world dialects) or attributes (old dialect); both forms are accepted everywhere.
// Appended to `out` as one Model, or one per part of an imported file (cg/import.hpp): each part
// drawn with the file's own material and texture unless the element gives its own.
void read_model(const tinyxml2::XMLElement& e, const LoadContext& ctx, AssetResolver& assets,
                std::vector<Model>& out);

}  // namespace cg::scene
