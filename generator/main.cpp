// generator: tessellates primitives and Bezier patches into model files.
// Exit status: 0 success, 1 a file could not be read or written, 2 bad command line.
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cg/error.hpp"
#include "cg/model_io.hpp"
#include "cg/input_file.hpp"
#include "cg/output_file.hpp"
#include "cg/text.hpp"
#include "cg/version.hpp"
#include "commands.hpp"

namespace {

using cg::generator::ArgumentError;
using cg::generator::Command;

// Refuse outputs bigger than this: a typo (sphere 1 100000 100000) should not fill a disk.
constexpr double kMaxOutputBytes = 4.0 * (1ull << 30);

void print_usage(std::FILE* to) {
  std::fprintf(to, "usage: generator [--indexed] <primitive> <arguments...> <output file>\n\n");
  std::fprintf(to, "primitives:\n");
  for (const Command& c : cg::generator::commands()) {
    std::string line = "  " + c.names[0];
    for (const auto& a : c.args) line += " <" + a + ">";
    line += " <file>";
    std::fprintf(to, "%-58s %s\n", line.c_str(), c.summary.c_str());
    if (c.names.size() > 1) {
      std::string aliases;
      for (std::size_t i = 1; i < c.names.size(); ++i) aliases += (i > 1 ? ", " : "") + c.names[i];
      std::fprintf(to, "%-58s (also: %s)\n", "", aliases.c_str());
    }
  }
  std::fprintf(to,
               "\noutput: the file's name picks the format: *.obj writes Wavefront OBJ; *.glb writes\n"
               "  glTF 2.0 binary, *.gltf glTF JSON with its .bin beside it; otherwise\n"
               "  the project's .3d text format (a triangle list). --indexed writes the indexed\n"
               "  form (shared vertices + indices) to <file>.indexed; patch output is always\n"
               "  indexed. Formats: docs/formats.md.\n"
               "options: --indexed, --help, --version\n"
               "example: generator sphere 1 10 10 sphere_1_10_10.3d\n");
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "generator: %s\n", cg::message_line(message).c_str());
  print_usage(stderr);
  return 2;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// What the command line asks for.
struct Request {
  bool indexed = false;
  const Command* command = nullptr;
  std::vector<std::string> values;  // the command's arguments, without the output file
  std::string out;
};

// Reads the command line into `r`; returns the exit status where the run ends here (--help,
// --version, a usage error).
std::optional<int> read_command_line(int argc, char** argv, Request& r) {
  std::vector<std::string> words;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      print_usage(stdout);
      return 0;
    }
    if (a == "--version") {
      std::printf("generator %s\n", cg::kVersion);
      return 0;
    }
    if (a == "--indexed") r.indexed = true;
    else if (a.size() > 1 && a[0] == '-' && a[1] == '-') return usage_error("unknown option " + cg::shown_name(a));
    else words.push_back(a);
  }
  if (words.empty()) return usage_error("missing primitive");
  r.command = cg::generator::find_command(words[0]);
  if (!r.command) return usage_error("unknown primitive " + cg::quoted(words[0]));
  const std::size_t want = r.command->args.size() + 1;
  if (words.size() - 1 != want) {
    std::string shape = r.command->names[0];
    for (const auto& a : r.command->args) shape += " <" + a + ">";
    return usage_error(words[0] + " takes " + std::to_string(want) + " arguments (" + shape +
                       " <file>), got " + std::to_string(words.size() - 1));
  }
  r.values.assign(words.begin() + 1, words.end() - 1);
  r.out = words.back();
  if (r.out.empty()) return usage_error("the output file name is empty");
  return std::nullopt;
}

// About how many bytes the model file will take, from the plan's exact counts.
double estimated_bytes(const cg::generator::Plan& plan, cg::ModelFormat format) {
  const double vertex_bytes = 80.0, index_bytes = 24.0;
  return format == cg::ModelFormat::kTriangles
             ? static_cast<double>(plan.triangles) * 3 * vertex_bytes
             : static_cast<double>(plan.vertices) * vertex_bytes + static_cast<double>(plan.triangles) * index_bytes;
}

const char* format_name(cg::ModelFormat format) {
  return format == cg::ModelFormat::kObj       ? "OBJ"
         : format == cg::ModelFormat::kGltf    ? "glTF"
         : format == cg::ModelFormat::kIndexed ? "indexed"
                                               : "triangle list";
}

// Plans, builds and writes the model; returns the exit status.
int generate(Request r) {
  try {
    cg::record_inputs_read();  // the patch file: never written over (cg/input_file.hpp)
    const cg::generator::Plan plan = r.command->plan(r.values);
    // The name as given must be writable before ".indexed" is added to it ("." is a folder, not
    // a file to be called "..indexed"); checked before the work, not after.
    cg::check_output_path(r.out);
    const cg::ModelFormat format = cg::format_for_path(r.out, r.indexed || plan.always_indexed);
    if (format == cg::ModelFormat::kIndexed && !ends_with(r.out, ".indexed")) r.out += ".indexed";
    if (const std::string read = cg::input_read_as(r.out); !read.empty())
      return usage_error("the output " + cg::shown_path(r.out) + " is " + read +
                         " of this run; an output never overwrites an input");

    const double estimate = estimated_bytes(plan, format);
    if (estimate > kMaxOutputBytes || plan.vertices > 0xffffffffull)
      return usage_error("this would write about " + cg::human_bytes(static_cast<std::uint64_t>(estimate)) + " (" +
                         std::to_string(plan.triangles) + " triangles); the limit is 4 GiB");

    const bool show_progress = ::isatty(2) && plan.triangles > 1'000'000;
    if (show_progress) std::fprintf(stderr, "generator: building %llu triangles...\n",
                                    static_cast<unsigned long long>(plan.triangles));
    const cg::Mesh mesh = plan.build();
    if (show_progress) std::fprintf(stderr, "generator: writing %s...\n", cg::shown_path(r.out).c_str());
    const std::uint64_t bytes = cg::write_model_file(r.out, mesh, format);
    const std::uint64_t vertices = format == cg::ModelFormat::kTriangles && mesh.indexed()
                                       ? mesh.indices.size()
                                       : mesh.vertices.size();
    std::printf("wrote %s: %llu vertices, %llu triangles (%s, %s)\n", cg::shown_path(r.out).c_str(),
                static_cast<unsigned long long>(vertices), static_cast<unsigned long long>(mesh.triangle_count()),
                format_name(format), cg::human_bytes(bytes).c_str());
    return 0;
  } catch (const ArgumentError& e) {
    return usage_error(e.what());
  } catch (const cg::UserError& e) {
    std::fprintf(stderr, "generator: %s\n", cg::message_line(e.what()).c_str());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "generator: out of memory\n");
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  Request request;
  if (const std::optional<int> status = read_command_line(argc, argv, request)) return *status;
  return generate(std::move(request));
}
