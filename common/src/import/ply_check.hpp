#pragma once
#include <cstdint>
#include <span>
#include <string>

namespace cg::import::detail {

// Throws UserError naming `name` when the PLY file's header does not parse or its body does not
// hold what the header promises (ply_check.cpp says exactly what is checked).
void check_ply(std::span<const std::uint8_t> bytes, const std::string& name);

}  // namespace cg::import::detail
