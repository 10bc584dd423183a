#pragma once
// What the engine may write to: names in a known output format, and never one of the files the
// run reads (the scene, its models and textures, the input script).
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "output/video_format.hpp"
#include "scene/scene.hpp"

namespace cg::engine {

struct OutputFormat {
  std::string_view extension;    // with the dot, lower case: ".png"
  std::string_view description;  // "PNG image", for messages; a literal (NUL-terminated)
  std::optional<output::VideoKind> video;  // the video it is, if it is one (see video_format.hpp)
};

// The formats an output file name may end in (matched without case): the one table of output
// extensions, which output::video_kind_of reads too. To add a format, add its row in
// output_names.cpp and handle it where frames are written.
std::span<const OutputFormat> output_formats();
// The format `path` names by its extension, or nullptr.
const OutputFormat* output_format_of(std::string_view path);
// Empty when `path` may name an output; otherwise why not, for a message about `flag` ("--output
// scene.xml: ..."). An existing character device or FIFO (/dev/null, a pipe to another program)
// is written in place, whatever its name, and is always accepted here.
std::string output_name_problem(const std::string& path);
// True when `path` is an existing character device or FIFO, which outputs are written into in
// place (see cg::OutputFile).
bool written_in_place(const std::string& path);

// The files one run reads, by identity (device and inode), so that an output reached through
// any other name, a link or a hard link, is still recognised.
class RunInputs {
 public:
  RunInputs(const scene::Scene& scene, const std::string& script);
  // What `path` is, when it is one of the inputs ("the scene file", "the model file x.3d (scene.xml:4)");
  // empty otherwise (a path that does not exist yet is never an input).
  std::string input_named(const std::string& path) const;
  // When `path` is one of the inputs, the end of the refusal every writer gives ("the model file
  // x.3d (scene.xml:4) of this run; an output never overwrites an input"), for a message that
  // starts "OPTION PATH is " or "... which is "; empty otherwise.
  std::string overwrite_refusal(const std::string& path) const;

 private:
  struct Input {
    unsigned long long device = 0, inode = 0;
    std::string role;
  };
  void add(const std::string& path, std::string role);
  std::vector<Input> inputs_;
};

}  // namespace cg::engine
