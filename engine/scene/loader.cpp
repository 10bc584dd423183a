// load_scene / parse_scene: repair the text, parse it, check the root, walk the group tree.
#include <string>

#include "anim/extent.hpp"
#include "cg/text.hpp"
#include "scene/asset_resolver.hpp"
#include "scene/attributes.hpp"
#include "scene/elements.hpp"
#include "scene/load_context.hpp"
#include "scene/scene.hpp"
#include "scene/xml_balance.hpp"
#include "scene/xml_document.hpp"
#include "scene/xml_limits.hpp"
#include "scene/xml_repair.hpp"

namespace cg::scene {

namespace {

using tinyxml2::XMLElement;

class TreeReader {
 public:
  TreeReader(const LoadContext& ctx, AssetResolver& assets, Scene& scene)
      : ctx_(ctx), assets_(assets), scene_(scene) {}

  // Appends `e` and its subtree to Scene::groups in pre-order. Recursion depth is bounded by
  // the XML parser's element depth limit (kMaxXmlDepth), so it cannot overflow the stack.
  void group(const XMLElement& e, int parent) {
    const std::size_t index = add_group(parent, ctx_.at(e));
    Attributes(e, ctx_).warn_unknown();
    for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (is(*c, "transform")) {
        Attributes(*c, ctx_).warn_unknown();
        for (const XMLElement* t = c->FirstChildElement(); t; t = t->NextSiblingElement())
          if (!read_transform(*t, ctx_, scene_.groups[index].transforms)) ctx_.unknown_element(*t);
      } else if (read_transform(*c, ctx_, scene_.groups[index].transforms)) {
        // the old dialect's transforms directly in <group>
      } else if (!member(*c, index)) {
        ctx_.unknown_element(*c);
      }
    }
  }

  // <models>, <model> or <group> under group `index`; false for anything else.
  bool member(const XMLElement& e, std::size_t index) {
    if (is(e, "models")) {
      Attributes(e, ctx_).warn_unknown();
      for (const XMLElement* m = e.FirstChildElement(); m; m = m->NextSiblingElement()) {
        if (is(*m, "model")) {
          read_model(*m, ctx_, assets_, scene_.groups[index].models);
        } else {
          ctx_.unknown_element(*m);
        }
      }
    } else if (is(e, "model")) {
      read_model(e, ctx_, assets_, scene_.groups[index].models);
    } else if (is(e, "group")) {
      group(e, static_cast<int>(index));
    } else {
      return false;
    }
    return true;
  }

  std::size_t add_group(int parent, SourcePos where) {
    Group g;
    g.parent = parent;
    g.where = std::move(where);
    scene_.groups.push_back(std::move(g));
    return scene_.groups.size() - 1;
  }

 private:
  const LoadContext& ctx_;
  AssetResolver& assets_;
  Scene& scene_;
};

bool is_tree_part(const XMLElement& e) { return is(e, "group") || is(e, "models") || is(e, "model"); }

// Everything under <world> or <scene>. The group tree comes first in Scene::groups: the file's
// one top-level <group> becomes the root; several top-level groups, or models directly under
// the root element (old dialect), hang from a synthetic root at the root element's line.
void read_root(const XMLElement& root, const LoadContext& ctx, AssetResolver& assets, Scene& scene) {
  int groups = 0, others = 0;
  for (const XMLElement* c = root.FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (is(*c, "group")) ++groups;
    else if (is_tree_part(*c)) ++others;
  }
  TreeReader tree(ctx, assets, scene);
  const bool synthetic = groups != 1 || others > 0;
  if (synthetic) tree.add_group(-1, ctx.at(root));

  bool have_window = false, have_camera = false;
  for (const XMLElement* c = root.FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (is_tree_part(*c)) {
      if (synthetic) tree.member(*c, 0);
      else tree.group(*c, -1);
    } else if (is(*c, "window") || is(*c, "camera")) {
      bool& seen = is(*c, "window") ? have_window : have_camera;
      if (seen) {
        ctx.warn(c->GetLineNum(), "second " + tag(*c) + " ignored");
      } else if (is(*c, "window")) {
        scene.window = read_window(*c, ctx);
      } else {
        scene.camera = read_camera(*c, ctx);
      }
      seen = true;
    } else if (is(*c, "lights")) {
      read_lights(*c, ctx, scene.lights);
    } else {
      ctx.unknown_element(*c);
    }
  }
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& path, const LoadOptions& options) {
  Scene scene;
  scene.file = path;
  scene.options = options;
  LoadContext ctx{path, Dialect::kWorld, &scene.warnings, options.strict};
  if (text.size() >= 2 && ((text[0] == '\xFF' && text[1] == '\xFE') || (text[0] == '\xFE' && text[1] == '\xFF')))
    throw UserError(SourcePos{path, 0}, "the file is UTF-16 text; save it as UTF-8 (or plain ASCII)");
  if (text.find('\0') != std::string::npos)
    throw UserError(SourcePos{path, 0}, "the file holds NUL bytes: not a text scene file (UTF-16 or binary?)");

  RepairedXml repaired = repair_xml(text);
  for (const XmlRepair& r : repaired.repairs) ctx.warn(r.line, r.what);
  if (!ctx.strict)
    if (const std::optional<TagMend> mend = balance_closing_tags(repaired.text))
      ctx.assume(Assumption::kClosingTag, mend->line, "closing tags that do not match", mend->what);
  const std::vector<DroppedAttributes> dropped = drop_excess_attributes(repaired.text);
  for (const DroppedAttributes& d : dropped)
    ctx.warn(d.line, std::string(1, '<').append(shown_name(d.element)).append("> has ") + grouped(d.total) +
                         " attributes; those after the first " + std::to_string(kMaxAttributes) + " are ignored");
  tinyxml2::XMLDocument doc;
  parse_xml(doc, repaired.text, path);

  const XMLElement* root = doc.RootElement();
  if (!root) ctx.fail(1, "no XML element in the file (expected <world> or <scene>)");
  if (is(*root, "scene")) {
    ctx.dialect = Dialect::kOldScene;
  } else if (!is(*root, "world")) {
    ctx.fail(*root, "root element is " + tag(*root) + "; a scene file's root is <world> or <scene>");
  }
  scene.dialect = ctx.dialect;
  Attributes(*root, ctx).warn_unknown();
  for (const XMLElement* e = root->NextSiblingElement(); e; e = e->NextSiblingElement())
    ctx.warn(e->GetLineNum(), "element " + tag(*e) + " after the root " + tag(*root) + " ignored");

  AssetResolver assets(path, options, scene, ctx);
  try {
    read_root(*root, ctx, assets, scene);
  } catch (const UserError& e) {
    // An error about an element whose attributes were cut short may be about one of those.
    for (const DroppedAttributes& d : dropped)
      if (d.line == e.where().line && e.where().file == path)
        throw UserError(e.where(), e.bare() + " (attributes after the first " + std::to_string(kMaxAttributes) +
                                       " of this element were ignored)");
    throw;
  }
  ctx.finish_warnings();
  if (!scene.camera.from_file) scene.camera = anim::frame_scene(scene);
  return scene;
}

Scene load_scene(const std::string& path, const LoadOptions& options) {
  return parse_scene(read_file(path, kMaxSceneFileBytes, "scene file"), path, options);
}

}  // namespace cg::scene
