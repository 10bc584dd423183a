#include "export/node_tree.hpp"

#include <cmath>
#include <filesystem>

#include <glm/gtc/quaternion.hpp>

#include "anim/evaluate.hpp"

namespace cg::gltf_export {

namespace {

using gltf::Json;

// A node's local transform, T * R * S.
struct Trs {
  glm::vec3 t{0.0f};
  glm::quat r{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 s{1.0f};
  bool used = false;

  bool uniform_scale() const {
    const float m = std::max({std::abs(s.x), std::abs(s.y), std::abs(s.z)});
    return std::abs(s.x - s.y) <= 1e-7f * m && std::abs(s.y - s.z) <= 1e-7f * m;
  }
};

glm::quat rotation_of(const glm::mat4& m) { return glm::normalize(glm::quat_cast(glm::mat3(m))); }

std::string place(const SourcePos& where) {
  const std::string file = std::filesystem::path(where.file).filename().string();
  return where.line > 0 ? file + ":" + std::to_string(where.line) : file;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

Json node_json(const Trs& trs, const std::string& name) {
  Json node = Json::object();
  node["name"] = name;
  if (trs.t != glm::vec3(0.0f)) node["translation"] = gltf::vec(trs.t);
  if (trs.r != glm::quat(1.0f, 0.0f, 0.0f, 0.0f))
    node["rotation"] = gltf::vec(glm::vec4(trs.r.x, trs.r.y, trs.r.z, trs.r.w));
  if (trs.s != glm::vec3(1.0f)) node["scale"] = gltf::vec(trs.s);
  return node;
}

class Builder {
 public:
  Builder(gltf::Document& doc, NodeTree& tree) : doc_(doc), tree_(tree) {}

  // Adds a node as a child of `parent` (-1: a root); returns it.
  int add(Json node, int parent) {
    const int index = doc_.push("nodes", std::move(node));
    ++tree_.nodes;
    if (parent < 0) tree_.roots.push_back(index);
    else {
      Json& children = doc_.json["nodes"][static_cast<std::size_t>(parent)]["children"];
      if (!children.is_array()) children = Json::array();
      children.push_back(index);
    }
    return index;
  }

  // The chain of `group`'s transforms under `parent`; returns its last node.
  int chain(const scene::Group& group, std::size_t index, int parent) {
    std::string name = "group " + std::to_string(index) + " (" + place(group.where) + ")";
    int last = parent;
    Trs open;
    auto flush = [&](bool always) {
      if (!open.used && !always) return;
      last = add(node_json(open, name.empty() ? "static transforms" : name), last);
      name.clear();
      open = Trs{};
    };
    for (const scene::Transform& tr : group.transforms) {
      if (const auto* move = std::get_if<scene::Translate>(&tr.op)) {
        open.t += open.r * (open.s * move->offset);
      } else if (const auto* scale = std::get_if<scene::Scale>(&tr.op)) {
        open.s *= scale->factors;
      } else if (std::holds_alternative<scene::Rotate>(tr.op)) {
        if (!open.uniform_scale()) flush(false);
        open.r = glm::normalize(open.r * rotation_of(anim::transform_matrix(tr, 0.0)));
      } else {
        flush(false);
        const glm::mat4 at0 = anim::transform_matrix(tr, 0.0);
        Trs timed;
        std::string what;
        if (const auto* spin = std::get_if<scene::TimedRotate>(&tr.op)) {
          timed.r = rotation_of(at0);
          what = "rotate time=" + number_text(spin->period);
        } else {
          const auto& path = std::get<scene::TimedTranslate>(tr.op);
          timed.t = glm::vec3(at0[3]);
          if (path.align) timed.r = rotation_of(at0);
          what = std::string("translate time=") + number_text(path.period) + (path.align ? " align" : "");
        }
        const std::string label = what + " (" + place(tr.where) + ")";
        last = add(node_json(timed, name.empty() ? label : name + ", " + label), last);
        name.clear();
        tree_.animated.push_back({last, &tr});
        continue;
      }
      open.used = true;
    }
    flush(last == parent);
    return last;
  }

 private:
  gltf::Document& doc_;
  NodeTree& tree_;
};

}  // namespace

NodeTree add_group_nodes(gltf::Document& doc, const scene::Scene& scene,
                         const std::function<int(const scene::Model&)>& mesh_for) {
  NodeTree tree;
  Builder builder(doc, tree);
  std::vector<int> last(scene.groups.size(), -1);
  for (std::size_t g = 0; g < scene.groups.size(); ++g) {
    const scene::Group& group = scene.groups[g];
    const int parent = group.parent >= 0 ? last[static_cast<std::size_t>(group.parent)] : -1;
    last[g] = builder.chain(group, g, parent);
    // The node whose world matrix is the group's (anim::Animator::group_world), for players and
    // tests that compare the two.
    doc.json["nodes"][static_cast<std::size_t>(last[g])]["extras"]["cg_group"] = g;
    std::vector<std::pair<int, const scene::Model*>> drawn;
    for (const scene::Model& model : group.models)
      if (const int mesh = mesh_for(model); mesh >= 0) drawn.emplace_back(mesh, &model);
    if (drawn.size() == 1) {
      doc.json["nodes"][static_cast<std::size_t>(last[g])]["mesh"] = drawn[0].first;
    } else {
      for (const auto& [mesh, model] : drawn)
        builder.add({{"name", model->file + " (" + place(model->where) + ")"}, {"mesh", mesh}}, last[g]);
    }
  }
  return tree;
}

}  // namespace cg::gltf_export
