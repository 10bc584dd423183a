#include "output/output_names.hpp"

#include <sys/stat.h>

#include <array>

#include "cg/text.hpp"

namespace cg::engine {

namespace {

constexpr std::array kFormats{
    OutputFormat{".png", "PNG image", std::nullopt},
    // All the frames as one video, encoded by ffmpeg (output/video_sink.hpp).
    OutputFormat{".mp4", "H.264 MP4 video", output::VideoKind::kMp4},
    OutputFormat{".webm", "VP9 WebM video", output::VideoKind::kWebm},
    OutputFormat{".gif", "animated GIF", output::VideoKind::kGif},
};

std::string extension_of(std::string_view path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash) || dot + 1 == path.size())
    return {};
  return to_lower(path.substr(dot));
}

}  // namespace

std::span<const OutputFormat> output_formats() { return kFormats; }

const OutputFormat* output_format_of(std::string_view path) {
  const std::string ext = extension_of(path);
  for (const OutputFormat& f : kFormats)
    if (ext == f.extension) return &f;
  return nullptr;
}

bool written_in_place(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && (S_ISCHR(info.st_mode) || S_ISFIFO(info.st_mode));
}

std::string output_name_problem(const std::string& path) {
  if (written_in_place(path) || output_format_of(path)) return {};
  std::string known;
  for (std::size_t i = 0; i < kFormats.size(); ++i)
    known += (i == 0 ? "" : i + 1 == kFormats.size() ? " or " : ", ") + std::string(kFormats[i].extension);
  const std::string ext = extension_of(path);
  return (ext.empty() ? "has no extension" : "ends in " + quoted(ext)) + "; the engine writes " + known +
         " files (name it FILE" + std::string(kFormats.front().extension) + ")";
}

RunInputs::RunInputs(const scene::Scene& scene, const std::string& script) {
  add(scene.file, "the scene file");
  for (const scene::MeshAsset& m : scene.meshes) add(m.path, "the model file " + shown_path(m.path));
  for (const scene::TextureAsset& t : scene.textures) add(t.path, "the texture " + shown_path(t.path));
  if (!script.empty()) add(script, "the input script");
}

void RunInputs::add(const std::string& path, std::string role) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return;
  inputs_.push_back({static_cast<unsigned long long>(info.st_dev), static_cast<unsigned long long>(info.st_ino),
                     std::move(role)});
}

std::string RunInputs::input_named(const std::string& path) const {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return {};
  for (const Input& in : inputs_)
    if (in.device == static_cast<unsigned long long>(info.st_dev) && in.inode == static_cast<unsigned long long>(info.st_ino))
      return in.role;
  return {};
}

std::string RunInputs::overwrite_refusal(const std::string& path) const {
  const std::string input = input_named(path);
  return input.empty() ? input : input + " of this run; an output never overwrites an input";
}

}  // namespace cg::engine
