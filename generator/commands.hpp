#pragma once
// The generator's command table: each command's name(s), arguments and how it builds its mesh.
// main.cpp only dispatches; validation of every argument happens here, before any work.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cg/mesh.hpp"

namespace cg::generator {

// A validated request: what to build and how big the result will be (exact, by formula).
struct Plan {
  std::uint64_t vertices = 0;   // unique vertices (indexed form)
  std::uint64_t triangles = 0;
  bool always_indexed = false;  // patch output is indexed, as the course's report defined it
  std::function<Mesh()> build;
};

struct Command {
  std::vector<std::string> names;  // first is the main name, the rest aliases
  std::vector<std::string> args;   // argument names as shown in usage, without the output file
  std::string summary;
  // Throws ArgumentError for any bad argument; `values` has exactly args.size() entries.
  std::function<Plan(const std::vector<std::string>& values)> plan;
};

class ArgumentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

const std::vector<Command>& commands();
const Command* find_command(const std::string& name);

}  // namespace cg::generator
