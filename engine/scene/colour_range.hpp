#pragma once
// Colours and shininess outside their ranges, read as a course engine passed them to OpenGL
// (which clamps colours to 0..1) and as the file most likely meant them.
#include <functional>
#include <string>

#include <glm/glm.hpp>

#include "scene/load_context.hpp"

namespace cg::scene {

// The refusal for channel `channel` (0 R, 1 G, 2 B) holding `value`: the message strict reading
// gives.
using ChannelRefusal = std::function<std::string(int channel, float value)>;

// A colour on the 0..1 scale. One with a channel past 1 and every channel a whole number within
// 0..255 was written on the 0..255 scale: divided by 255 (an assumption). Otherwise channels outside 0..1
// are clamped (an assumption).
glm::vec3 unit_colour(glm::vec3 c, int line, const LoadContext& ctx, const ChannelRefusal& refusal);

// One channel on the 0..255 scale; outside it, clamped (an assumption).
float byte_channel(float value, int line, const LoadContext& ctx, const std::string& refusal);

// GL_SHININESS, 0..128; outside it, clamped (an assumption).
float shininess_in_range(float value, int line, const LoadContext& ctx);

}  // namespace cg::scene
