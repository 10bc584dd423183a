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
  std::fprintf(to, "usage: generator [--indexed] <primitive> <arguments...> <output file>\n");
  std::fprintf(to, "       generator [--indexed] [--layout NAME] convert <model file> <output file>\n\n");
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
               "convert: reads a model file in any layout the engine reads (ours, OBJ, and the\n"
               "  layouts other groups' generators write, told by content or named with --layout)\n"
               "  and writes it as the output file's name says. Layouts: docs/formats.md.\n"
               "options: --indexed, --layout NAME, --help, --version\n"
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
  std::string layout;                // convert's --layout
  bool convert = false;              // generator convert IN OUT: values[0] is IN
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
    if (a == "--indexed") {
      r.indexed = true;
    } else if (a == "--layout") {
      if (i + 1 >= argc) return usage_error("--layout needs a value");
      r.layout = argv[++i];
      if (const std::optional<std::string> bad = cg::model_layout_error(r.layout)) return usage_error("--layout: " + *bad);
    } else if (a.size() > 1 && a[0] == '-' && a[1] == '-') return usage_error("unknown option " + cg::shown_name(a));
    else words.push_back(a);
  }
  if (words.empty()) return usage_error("missing primitive");
  if (words[0] == "convert") {
    if (words.size() != 3)
      return usage_error("convert takes 2 arguments (convert <model file> <output file>), got " +
                         std::to_string(words.size() - 1));
    r.convert = true;
    r.values = {words[1]};
    r.out = words[2];
    if (r.out.empty()) return usage_error("the output file name is empty");
    return std::nullopt;
  }
  if (!r.layout.empty()) return usage_error("--layout is for convert");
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

// The output's format from its name (".indexed" added where the indexed form is asked for
// without it), after checking that the name can be written: the name as given must be writable
// before ".indexed" is added to it ("." is a folder, not a file to be called "..indexed").
cg::ModelFormat output_format(std::string& out, bool indexed) {
  cg::check_output_path(out);
  const cg::ModelFormat format = cg::format_for_path(out, indexed);
  if (format == cg::ModelFormat::kIndexed && !ends_with(out, ".indexed")) out += ".indexed";
  return format;
}

// The refusal of an output that is one of the run's inputs, or empty.
std::string input_refusal(const std::string& out) {
  const std::string read = cg::input_read_as(out);
  if (read.empty()) return {};
  return "the output " + cg::shown_path(out) + " is " + read + " of this run; an output never overwrites an input";
}

void print_written(const std::string& out, const cg::Mesh& mesh, cg::ModelFormat format, std::uint64_t bytes) {
  const std::uint64_t vertices = format == cg::ModelFormat::kTriangles && mesh.indexed()
                                     ? mesh.indices.size()
                                     : mesh.vertices.size();
  std::printf("wrote %s: %llu vertices, %llu triangles (%s, %s)\n", cg::shown_path(out).c_str(),
              static_cast<unsigned long long>(vertices), static_cast<unsigned long long>(mesh.triangle_count()),
              format_name(format), cg::human_bytes(bytes).c_str());
}

// Runs `work`, turning what it throws into the exit status: 2 with the usage for a bad argument,
// 1 for a file that cannot be read or written.
template <typename Work>
int reporting_errors(const Work& work) {
  try {
    return work();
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

// generator convert IN OUT: any model file the engine reads as ours, OBJ or glTF. How a file in
// another group's layout was read goes to stderr, as the engine says it.
int convert(Request r) {
  return reporting_errors([&] {
    cg::record_inputs_read();  // the model file: never written over (cg/input_file.hpp)
    const cg::ModelFormat format = output_format(r.out, r.indexed);
    const cg::ModelReading read = cg::read_model_file_as(r.values[0], r.layout);
    if (const std::string refusal = input_refusal(r.out); !refusal.empty()) return usage_error(refusal);
    if (!read.note.empty()) std::fprintf(stderr, "generator: %s\n", cg::message_line(read.note).c_str());
    if (read.mesh.triangle_count() == 0)
      throw cg::UserError(cg::SourcePos{r.values[0], 0}, "the model has no triangles to write");
    // (welded here, not inside the writer, so that the line printed counts what was written)
    const cg::Mesh mesh =
        format == cg::ModelFormat::kIndexed && !read.mesh.indexed() ? cg::weld_identical(read.mesh) : read.mesh;
    print_written(r.out, mesh, format, cg::write_model_file(r.out, mesh, format));
    return 0;
  });
}

// Plans, builds and writes the model; returns the exit status.
int generate(Request r) {
  return reporting_errors([&] {
    cg::record_inputs_read();  // the patch file: never written over (cg/input_file.hpp)
    const cg::generator::Plan plan = r.command->plan(r.values);
    const cg::ModelFormat format = output_format(r.out, r.indexed || plan.always_indexed);
    if (const std::string refusal = input_refusal(r.out); !refusal.empty()) return usage_error(refusal);

    const double estimate = estimated_bytes(plan, format);
    if (estimate > kMaxOutputBytes || plan.vertices > 0xffffffffull)
      return usage_error("this would write about " + cg::human_bytes(static_cast<std::uint64_t>(estimate)) + " (" +
                         std::to_string(plan.triangles) + " triangles); the limit is 4 GiB");

    const bool show_progress = ::isatty(2) && plan.triangles > 1'000'000;
    if (show_progress) std::fprintf(stderr, "generator: building %llu triangles...\n",
                                    static_cast<unsigned long long>(plan.triangles));
    const cg::Mesh mesh = plan.build();
    if (show_progress) std::fprintf(stderr, "generator: writing %s...\n", cg::shown_path(r.out).c_str());
    print_written(r.out, mesh, format, cg::write_model_file(r.out, mesh, format));
    return 0;
  });
}

}  // namespace

int main(int argc, char** argv) {
  Request request;
  if (const std::optional<int> status = read_command_line(argc, argv, request)) return *status;
  return request.convert ? convert(std::move(request)) : generate(std::move(request));
}
