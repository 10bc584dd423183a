// Writing glTF documents as .glb or as .gltf with its files beside it (cg/gltf.hpp).
#include <cstring>
#include <filesystem>

#include "cg/error.hpp"
#include "cg/gltf.hpp"
#include "cg/gltf_mesh_file.hpp"
#include "cg/output_file.hpp"
#include "cg/text.hpp"

namespace cg::gltf {

namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

bool has_suffix(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && iequals(std::string_view(s).substr(s.size() - suffix.size()), suffix);
}

std::string dump(const Json& json, int indent) {
  // Names come from file names, which need not be UTF-8: invalid bytes become U+FFFD.
  return json.dump(indent, ' ', false, Json::error_handler_t::replace);
}

void put_u32(OutputFile& out, std::uint32_t v) {
  char b[4];
  for (int i = 0; i < 4; ++i) b[i] = static_cast<char>((v >> (8 * i)) & 0xff);  // little-endian
  out.put(std::string_view(b, 4));
}

// A relative URI for a file name: everything but unreserved characters percent-encoded.
std::string uri_for(const std::string& name) {
  static const char* const kHex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : name) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') out += static_cast<char>(c);
    else out += '%', out += kHex[c >> 4], out += kHex[c & 15];
  }
  return out;
}

const char* extension_for(const std::string& mime) { return mime == "image/jpeg" ? ".jpg" : ".png"; }

std::vector<std::string> write_glb(const Document& doc, const std::string& path, const PathVet& vet) {
  if (vet) vet(path);
  Json json = doc.json;
  std::vector<std::uint8_t> bin = doc.bin;
  for (std::size_t i = 0; i < doc.images.size(); ++i) {
    const std::size_t offset = bin.size();
    const std::vector<std::uint8_t>& bytes = doc.images[i].bytes;
    bin.resize(offset + ((bytes.size() + 3) & ~std::size_t{3}), 0);
    std::memcpy(bin.data() + offset, bytes.data(), bytes.size());
    Json& views = json["bufferViews"];
    if (!views.is_array()) views = Json::array();
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes.size()}});
    json["images"][i]["bufferView"] = views.size() - 1;
  }
  if (!bin.empty()) json["buffers"] = Json::array({{{"byteLength", bin.size()}}});
  std::string text = dump(json, -1);
  text.resize((text.size() + 3) & ~std::size_t{3}, ' ');  // the JSON chunk is padded with spaces
  const std::uint64_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
  if (total > 0xffffffffull)
    throw UserError(SourcePos{path, 0}, "a .glb holds at most 4 GiB; this scene needs " +
                                            std::to_string(total) + " bytes (write .gltf instead)");
  OutputFile out(path);
  put_u32(out, kGlbMagic), put_u32(out, 2), put_u32(out, static_cast<std::uint32_t>(total));
  put_u32(out, static_cast<std::uint32_t>(text.size())), put_u32(out, kChunkJson);
  out.put(text);
  if (!bin.empty()) {
    put_u32(out, static_cast<std::uint32_t>(bin.size())), put_u32(out, kChunkBin);
    out.put(std::string_view(reinterpret_cast<const char*>(bin.data()), bin.size()));
  }
  out.commit();
  return {path};
}

std::vector<std::string> write_separate(const Document& doc, const std::string& path, const PathVet& vet) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const std::string stem = target.stem().string();
  auto beside = [&](const std::string& name) { return (target.parent_path() / name).string(); };
  Json json = doc.json;
  std::vector<std::string> written{path};
  std::string bin_name;
  std::vector<std::string> image_names;
  if (!doc.bin.empty()) bin_name = stem + ".bin";
  for (std::size_t i = 0; i < doc.images.size(); ++i)
    image_names.push_back(stem + "_" + std::to_string(i) + extension_for(doc.images[i].mime));
  if (vet) {
    vet(path);
    if (!bin_name.empty()) vet(beside(bin_name));
    for (const std::string& name : image_names) vet(beside(name));
  }
  // The main file is committed last, so a .gltf never names a file that is not there.
  std::vector<std::unique_ptr<OutputFile>> parts;
  if (!bin_name.empty()) {
    json["buffers"] = Json::array({{{"byteLength", doc.bin.size()}, {"uri", uri_for(bin_name)}}});
    parts.push_back(std::make_unique<OutputFile>(beside(bin_name)));
    parts.back()->put(std::string_view(reinterpret_cast<const char*>(doc.bin.data()), doc.bin.size()));
  }
  for (std::size_t i = 0; i < doc.images.size(); ++i) {
    json["images"][i]["uri"] = uri_for(image_names[i]);
    json["images"][i].erase("mimeType");
    parts.push_back(std::make_unique<OutputFile>(beside(image_names[i])));
    const auto& bytes = doc.images[i].bytes;
    parts.back()->put(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  }
  OutputFile main(path);
  main.put(dump(json, 1));
  main.put('\n');
  // All or nothing: every part is complete (on disk, under its temporary name) before any old
  // file is replaced, so a full disk or any other failure leaves the old set as it was. Then the
  // renames, which need no space; the main file last, so a .gltf never names a file that is not
  // there.
  for (auto& part : parts) part->complete();
  main.complete();
  for (auto& part : parts) {
    part->commit();
    written.push_back(part->path());
  }
  main.commit();
  return written;
}

}  // namespace

bool is_gltf_path(const std::string& path) { return has_suffix(path, ".glb") || has_suffix(path, ".gltf"); }

std::vector<std::string> write_gltf(const Document& doc, const std::string& path, const PathVet& vet) {
  return has_suffix(path, ".glb") ? write_glb(doc, path, vet) : write_separate(doc, path, vet);
}

}  // namespace cg::gltf
