// The web viewer (web/) in a real browser: headless Chromium draws each scene's `engine --export`
// at a fixed time and size through the page's URL parameters (index.html?src=...&t=...&ui=0),
// and its screenshot is compared with the engine's own headless frame of the same scene, time
// and size. This proves the export's meaning with a renderer nobody here wrote (three.js's
// GLTFLoader, AnimationMixer and cameras), and that the page's engine look draws the engine's
// colours. The comparison is shown to bite: the engine's frame one frame later, of a model moved
// by about two pixels, or of a colour 10/255 off, fails it.
//
// The whole browser run happens once for the suite (one Chromium, pages one after another);
// ctest runs this executable as one test (label `browser`). The npm packages come from the
// browser_install fixture (scripts/npm-ci.sh into <build>/web and <build>/browser-driver).
// The suite skips, saying why, where node or chromium is not installed.
//
// The same scenes are also read by the page itself (index.html?scene=...: the engine's scene
// code compiled to WebAssembly, web/wasm) and compared with the same frames and thresholds; the
// warnings the page lists equal the engine's, a broken scene's message is the engine's, and an
// edit in the editor pane redraws. Those tests skip, saying why, where the module is not built
// (no emscripten).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cg/image.hpp"
#include "cg/text.hpp"
#include "support/image_compare.hpp"
#include "support/missing_tool.hpp"
#include "support/model_fixtures.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;

// Thresholds, chosen from the scores this test prints (SwiftShader in Chromium 156 against the
// engine on Mesa's llvmpipe, at 400x300; docs/web.md has the table):
//  - coverage IoU of the drawn (non-black) areas: 0.991-0.998 for the staff's scenes; a model
//    moved 1.2 px scores 0.959, the teapot of test_3_1 one frame (1/25 s) later 0.716. The demo
//    scores 0.972, its asteroids being dots of a pixel or two, where one pixel of rasterisation
//    is a whole dot; one frame later it scores 0.899, its camera moved by 0.2 units 0.891.
constexpr double kMinCoverageIoU = 0.98;
constexpr double kMinCoverageIoUDemo = 0.95;
//  - untextured scenes, the engine look: the share of pixels drawn in both whose colour differs
//    by more than 4/255 in a channel: 0 unlit, 0.9-1.1 % lit (edges, and per-vertex colours
//    interpolated a little differently); a sphere moved by about 2 px over the plane it stands
//    on: 5.1 %; the blue material 10/255 off: 26 %; the plane's: 59 %.
constexpr int kColourTolerance = 4;
constexpr double kMaxDifferingShare = 0.02;
//  - textured scenes: two samplings of one texture (and two JPEG decoders) differ pixel by pixel
//    however alike they look, so the colour is judged over 8x8 blocks drawn in both: 0.97 for
//    test_4_6, 0.29 for the demo; test_4_6's sphere moved by about 4 px: 2.37. The mean pixel
//    difference (5.8 and 1.7) is held loosely; three.js's own look scores 27 on test_4_3.
constexpr double kMaxBlockColourDifference = 1.5;
constexpr double kMaxMeanColourDifferenceTextured = 10.0;

constexpr int kWidth = 400, kHeight = 300;
constexpr double kFrame = 1.0 / 25.0;  // the engine's default --fps

struct Case {
  std::string name;
  std::string scene;  // the scene file
  std::string cwd;    // where the engine runs (models resolve there too)
  double t = 0.0;
  bool textured = false;
  bool demo = false;
};

struct Score {
  double iou = 0, colour = 0, differing = 0, blocks = 0;
};

Score score(const cg::Image& browser, const cg::Image& engine) {
  const auto f = cg::test::fill_score(browser, engine);
  return {f.coverage_iou, f.mean_colour_difference, cg::test::differing_share(browser, engine, kColourTolerance),
          cg::test::block_colour_difference(browser, engine)};
}

bool passes(const Score& s, const Case& c) {
  if (s.iou < (c.demo ? kMinCoverageIoUDemo : kMinCoverageIoU)) return false;
  if (c.textured) return s.blocks <= kMaxBlockColourDifference && s.colour <= kMaxMeanColourDifferenceTextured;
  return s.differing <= kMaxDifferingShare;
}

std::string describe(const Score& s) {
  char text[200];
  std::snprintf(text, sizeof text,
                "coverage IoU %.4f, mean colour difference %.2f, differing share %.4f, 8x8 blocks %.2f", s.iou,
                s.colour, s.differing, s.blocks);
  return text;
}

std::string number(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", t);
  return text;
}

// The rows of `image` from `top` down.
cg::Image below(const cg::Image& image, int top) {
  cg::Image out;
  out.width = image.width;
  out.height = std::max(image.height - top, 0);
  out.pixels.assign(image.pixels.begin() + static_cast<std::ptrdiff_t>(image.pixels.size() - std::size_t(out.height) * out.width * 4),
                    image.pixels.end());
  return out;
}

bool have(const std::string& program) {
  return cg::test::run_process({"/bin/sh", "-c", "command -v " + program + " >/dev/null"}).exit_code == 0;
}

class Browser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!have("node")) return skip("node is not installed (scripts/install-deps.sh installs it)");
    if (!have("chromium") && !std::getenv("CG_CHROMIUM"))
      return skip("chromium is not installed (scripts/install-deps.sh installs it)");
    for (const char* dir : {"/web/node_modules/three", "/browser-driver/node_modules/puppeteer-core"})
      if (!fs::exists(cg::test::binary_dir() + dir))
        return skip(std::string("no ") + dir + " in the build folder: the browser_install test installs it (ctest -L browser)");
    folder_ = cg::test::scratch_dir("browser");
    make_cases();
    if (!::testing::Test::HasFatalFailure()) make_variants();
    if (!fs::exists(cg::test::binary_dir() + "/web/scene_reader.wasm"))
      module_skip_ = "no scene module (scene_reader.wasm) beside the page: scripts/build.sh builds it where emscripten is "
                     "installed (scripts/install-deps.sh installs it)";
    else if (!::testing::Test::HasFatalFailure())
      make_scene_inputs();
    if (!::testing::Test::HasFatalFailure()) run_browser();
  }

  static void TearDownTestSuite() {
    if (table_.empty()) return;
    std::printf("\n%-28s %6s %12s %11s %10s %7s %8s\n", "browser vs engine frame", "t", "coverage IoU",
                "mean colour", "differing", "blocks", "seconds");
    for (const auto& row : table_) std::printf("%s\n", row.c_str());
  }

  void SetUp() override {
    if (!skip_reason_.empty()) CG_SKIP_MISSING(skip_reason_);
    ASSERT_FALSE(results_.empty()) << "the suite's set-up failed (see above)";
  }

  static void skip(const std::string& why) { skip_reason_ = why; }

  static void run_ok(const std::vector<std::string>& argv, const std::string& cwd) {
    const auto r = cg::test::run_process(argv, cwd);
    ASSERT_EQ(r.exit_code, 0) << argv[0] << " " << argv[1] << ":\n" << r.out << r.err;
  }

  static std::string size() { return std::to_string(kWidth) + "x" + std::to_string(kHeight); }
  static std::string engine_png(const std::string& name, double t) {
    return folder_ + "/" + name + "-engine-t" + number(t) + ".png";
  }
  static std::string browser_png(const std::string& key) { return folder_ + "/" + key + "-browser.png"; }

  static const Case& find(const std::string& name) {
    static const Case none;
    const auto it = std::find_if(cases_.begin(), cases_.end(), [&](const Case& c) { return c.name == name; });
    return it == cases_.end() ? none : *it;
  }

  // The demo, and the staff's scenes (copied with their textures into the scratch folder, the
  // models made there by the generator): each exported and drawn by the engine at its t.
  static void make_cases() {
    const std::string& dir = folder_;
    cases_.push_back({"solar", cg::test::source_dir() + "/examples/solar.xml", cg::test::binary_dir() + "/examples",
                      30.0, true, true});
    if (cg::test::official_available()) {
      const std::string official = cg::test::official_dir();
      for (const auto& m : cg::test::staff_model_commands(official)) {
        std::vector<std::string> argv = {CG_GENERATOR_EXE};
        argv.insert(argv.end(), m.begin(), m.end());
        run_ok(argv, dir);
      }
      for (const char* texture : {"box.jpg", "cone.jpg", "earth.jpg", "relva.jpg", "teapot.jpg"})
        fs::copy_file(fs::path(official) / "phase_4" / texture, fs::path(dir) / texture);
      // test_3_1 at 7.5 s: the teapot near the top of its path, nearest the camera.
      const std::vector<std::pair<std::string, double>> staff = {{"phase_2/test_2_4", 0.0},
                                                                 {"phase_3/test_3_1", 7.5},
                                                                 {"phase_4/test_4_3", 0.0},
                                                                 {"phase_4/test_4_5", 0.0},
                                                                 {"phase_4/test_4_6", 0.0}};
      for (const auto& [scene, t] : staff) {
        const std::string name = fs::path(scene).filename().string();
        fs::copy_file(official + "/" + scene + ".xml", dir + "/" + name + ".xml");
        cases_.push_back({name, dir + "/" + name + ".xml", dir, t, name == "test_4_6", false});
      }
    }
    write_obj_case(dir);
    cases_.push_back({"obj_box", dir + "/obj_box.xml", dir, 0.0, false, false});
    for (const Case& c : cases_) {
      // As scripts/serve-web.sh exports for the page: one animation a period, all played together.
      run_ok({CG_ENGINE_EXE, c.scene, "--export", dir + "/" + c.name + ".glb", "--export-animation", "loops",
              "--headless", "--output", engine_png(c.name, c.t), "--time", number(c.t), "--size", size()},
             c.cwd);
      if (::testing::Test::HasFatalFailure()) return;
    }
    if (!find("test_4_6").name.empty()) {  // as .gltf too: a JSON file, its .bin and images, to drop
      fs::create_directories(dir + "/gltf");
      run_ok({CG_ENGINE_EXE, find("test_4_6").scene, "--export", dir + "/gltf/test_4_6.gltf"}, dir);
    }
  }

  // A lit box as an OBJ file of quads with face normals and a material library (whose red the
  // scene's <color> overrides, in the engine as in the page, which does not read it).
  static void write_obj_case(const std::string& dir) {
    std::ofstream(dir + "/obj_box.mtl") << "newmtl red\nKd 1 0 0\n";
    std::ofstream obj(dir + "/obj_box.obj");
    obj << "# a unit box, written by hand\nmtllib obj_box.mtl\no box\n";
    for (int i = 0; i < 8; ++i) obj << "v " << (i & 1 ? 0.5 : -0.5) << ' ' << (i & 2 ? 0.5 : -0.5) << ' ' << (i & 4 ? 0.5 : -0.5) << "\n";
    obj << "vn 1 0 0\nvn -1 0 0\nvn 0 1 0\nvn 0 -1 0\nvn 0 0 1\nvn 0 0 -1\nusemtl red\n"
           "f 2//1 4//1 8//1 6//1\nf 1//2 5//2 7//2 3//2\nf 3//3 7//3 8//3 4//3\n"
           "f 1//4 2//4 6//4 5//4\nf 5//5 6//5 8//5 7//5\nf 1//6 3//6 4//6 2//6\n";
    std::ofstream(dir + "/obj_box.xml")
        << "<world>\n  <window width=\"400\" height=\"300\" />\n"
           "  <camera>\n    <position x=\"2\" y=\"1.6\" z=\"2.6\" />\n    <lookAt x=\"0\" y=\"0\" z=\"0\" />\n"
           "    <up x=\"0\" y=\"1\" z=\"0\" />\n    <projection fov=\"50\" near=\"0.1\" far=\"100\" />\n  </camera>\n"
           "  <lights>\n    <light type=\"directional\" dirx=\"0.4\" diry=\"1\" dirz=\"0.7\" />\n  </lights>\n"
           "  <group>\n    <transform>\n      <rotate angle=\"20\" x=\"0\" y=\"1\" z=\"0\" />\n    </transform>\n"
           "    <models>\n      <model file=\"obj_box.obj\">\n        <color>\n"
           "          <diffuse R=\"60\" G=\"140\" B=\"220\" />\n          <ambient R=\"40\" G=\"40\" B=\"40\" />\n"
           "        </color>\n      </model>\n    </models>\n  </group>\n</world>\n";
  }

  // The engine's frame of case `name`'s scene with every `from` replaced by `to`, at t.
  static void engine_variant(const std::string& label, const std::string& name, const std::string& from,
                             const std::string& to, double t) {
    const Case& c = find(name);
    if (c.name.empty()) return;
    std::string xml = cg::read_file(c.scene);
    ASSERT_NE(xml.find(from), std::string::npos) << from << " is not in " << c.scene;
    for (auto at = xml.find(from); at != std::string::npos; at = xml.find(from, at + to.size()))
      xml.replace(at, from.size(), to);
    const std::string scene = folder_ + "/" + label + ".xml";  // models resolve through c.cwd
    std::ofstream(scene) << xml;
    run_ok({CG_ENGINE_EXE, scene, "--headless", "--output", engine_png(label, t), "--time", number(t), "--size", size()},
           c.cwd);
  }

  // What must fail the comparison: the same scenes one frame later, or changed a little.
  static void make_variants() {
    for (const char* name : {"solar", "test_3_1"}) {
      const Case& c = find(name);
      if (c.name.empty()) continue;
      run_ok({CG_ENGINE_EXE, c.scene, "--headless", "--output", engine_png(c.name, c.t + kFrame), "--time",
              number(c.t + kFrame), "--size", size()},
             c.cwd);
    }
    // test_2_4's ring of cones 0.2 units up: 2.2 px on the screen.
    engine_variant("test_2_4-moved", "test_2_4", R"(<translate x="0" y="1" z="0" />)",
                   R"(<translate x="0" y="1.2" z="0" />)", 0);
    // test_4_3's sphere 0.02 units along x (about 2 px), over the plane it stands on.
    engine_variant("test_4_3-moved", "test_4_3", R"(<translate x = "0.5" y = "0.2" z = "0.5" />)",
                   R"(<translate x = "0.52" y = "0.2" z = "0.5" />)", 0);
    engine_variant("test_4_3-blue-off", "test_4_3", R"(<diffuse R="00" G="87" B="184" />)",
                   R"(<diffuse R="00" G="87" B="174" />)", 0);
    engine_variant("test_4_3-yellow-off", "test_4_3", R"(<diffuse R="254" G="221" B="0" />)",
                   R"(<diffuse R="254" G="211" B="0" />)", 0);
    // test_4_6's earth 0.05 units along x (about 4 px).
    engine_variant("test_4_6-moved", "test_4_6", R"(<translate x = "0.5" y = "0.2" z = "0.5" />)",
                   R"(<translate x = "0.55" y = "0.2" z = "0.5" />)", 0);
  }

  // What the page reads itself (?scene=): the demo with the files it names (scenes/demo/), the
  // lenient set with its models (scenes/lenient/, each file's warnings and its --strict refusal
  // by the engine recorded), and a scene with an XML error (scenes/broken/).
  static void make_scene_inputs() {
    const fs::path demo = fs::path(folder_) / "demo";
    fs::create_directories(demo);
    for (const auto& e : fs::directory_iterator(cg::test::binary_dir() + "/examples"))
      if (e.is_regular_file()) fs::copy_file(e.path(), demo / e.path().filename());
    for (const char* xml : {"solar.xml", "imported.xml"})
      fs::copy_file(fs::path(cg::test::source_dir()) / "examples" / xml, demo / xml);
    const std::string lenient = folder_ + "/lenient";
    fs::create_directories(lenient);
    for (const auto& m : std::vector<std::vector<std::string>>{
             {"sphere", "1", "12", "8", "sphere.3d"}, {"box", "1", "1", "box.3d"}, {"plane", "1", "1", "plane.3d"},
             {"cone", "1", "2", "8", "2", "cone.3d"}}) {
      std::vector<std::string> argv = {CG_GENERATOR_EXE};
      argv.insert(argv.end(), m.begin(), m.end());
      run_ok(argv, lenient);
    }
    for (const char* name : kLenientScenes) {
      fs::copy_file(cg::test::source_dir() + "/tests/data/lenient/" + name + ".xml", lenient + "/" + name + ".xml");
      const auto r = cg::test::run_process({CG_ENGINE_EXE, std::string(name) + ".xml", "--export", std::string(name) + ".glb"}, lenient);
      ASSERT_EQ(r.exit_code, 0) << name << ":\n" << r.err;
      engine_warnings_[name] = lines(r.err);
    }
    strict_error_ = engine_error({CG_ENGINE_EXE, std::string(kLenientScenes[0]) + ".xml", "--strict", "--export", "x.glb"}, lenient);
    fs::create_directories(folder_ + "/broken");
    std::ofstream(folder_ + "/broken/broken.xml") << "<world>\n  <group>\n    <models>\n      <model file=\"box.3d\" < />\n"
                                                     "    </models>\n  </group>\n</world>\n";
    broken_error_ = engine_error({CG_ENGINE_EXE, "broken.xml", "--export", "x.glb"}, folder_ + "/broken");
  }

  static std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    for (std::size_t at = 0; at < text.size();) {
      const std::size_t end = std::min(text.find('\n', at), text.size());
      if (end > at) out.push_back(text.substr(at, end - at));
      at = end + 1;
    }
    return out;
  }

  // The engine's one-line error for a run that must fail, without its "engine: " prefix.
  static std::string engine_error(const std::vector<std::string>& argv, const std::string& cwd) {
    const auto r = cg::test::run_process(argv, cwd);
    EXPECT_EQ(r.exit_code, 1) << argv[1] << ":\n" << r.err;
    const std::vector<std::string> all = lines(r.err);
    const std::string last = all.empty() ? "" : all.back();
    return last.starts_with("engine: ") ? last.substr(8) : last;
  }

  static std::string page(const std::string& name, double t, const std::string& extra = "") {
    return "index.html?src=scenes/" + name + ".glb&t=" + number(t) + "&ui=0" + extra;
  }

  static void run_browser() {
    nlohmann::json jobs = nlohmann::json::array();
    auto add = [&](const std::string& key, const std::string& url, bool screenshot) {
      nlohmann::json job = {{"page", url}, {"width", kWidth}, {"height", kHeight}};
      if (screenshot) job["screenshot"] = browser_png(key);
      job_of_[key] = jobs.size();
      jobs.push_back(std::move(job));
    };
    for (const Case& c : cases_) add(c.name, page(c.name, c.t), true);
    for (const char* name : {"test_4_3", "test_4_6"})  // three.js's own look: same geometry, other colours
      if (!find(name).name.empty()) add(std::string(name) + "-three", page(name, 0.0, "&look=three"), true);
    add("missing-file", "index.html?src=scenes/no_such_file.glb&t=0", false);
    if (module_skip_.empty()) add_scene_jobs(jobs, add);
    add("bad-time", "index.html?src=scenes/solar.glb&t=soon", false);
    if (!find("test_4_6").name.empty()) {  // a .gltf with its .bin and images dropped on the page
      add("dropped", "index.html?ui=0", true);
      nlohmann::json files = nlohmann::json::array();
      for (const auto& e : fs::directory_iterator(folder_ + "/gltf")) files.push_back("scenes/gltf/" + e.path().filename().string());
      std::sort(files.begin(), files.end());
      jobs.back()["drop"] = files;
    }
    const nlohmann::json spec = {{"root", cg::test::binary_dir() + "/web"},
                                 {"mounts", {{{"prefix", "/scenes/"}, {"dir", folder_}}}},
                                 {"results", folder_ + "/results.json"},
                                 {"timeout_s", 240},
                                 {"jobs", jobs}};
    std::ofstream(folder_ + "/jobs.json") << spec.dump(1);
    const auto r = cg::test::run_process(
        {"/usr/bin/env", "node", cg::test::binary_dir() + "/browser-driver/render_pages.mjs", folder_ + "/jobs.json"});
    std::printf("%s", r.err.c_str());
    ASSERT_EQ(r.exit_code, 0) << "the browser run failed:\n" << r.out << r.err;
    results_ = nlohmann::json::parse(cg::read_file(folder_ + "/results.json"));
    ASSERT_EQ(results_.size(), jobs.size());
  }

  static std::string scene_page(const std::string& scene, double t, const std::string& extra = "") {
    return "index.html?scene=scenes/" + scene + "&t=" + number(t) + "&ui=0" + extra;
  }

  // The pages of scenes read by the page itself: each case's scene (key NAME-scene), the lenient
  // set (lenient-NAME), one of them with strict=1, the broken and the imported scene, test_4_6
  // dropped with its files, and
  // test_2_4 edited twice in the editor pane: the ring 0.2 up (the engine's test_2_4-moved
  // frame), then a model that does not exist (an error; the picture stays).
  template <typename Add>
  static void add_scene_jobs(nlohmann::json& jobs, Add add) {
    for (const Case& c : cases_)
      add(c.name + "-scene", scene_page(c.demo ? "demo/solar.xml" : c.name + ".xml", c.t), true);
    for (const char* name : kLenientScenes) add(std::string("lenient-") + name, scene_page(std::string("lenient/") + name + ".xml", 0), false);
    add("lenient-strict", scene_page(std::string("lenient/") + kLenientScenes[0] + ".xml", 0, "&strict=1"), false);
    add("broken", scene_page("broken/broken.xml", 0), false);
    add("imported", scene_page("demo/imported.xml", 0), false);
    if (!find("test_4_6").name.empty()) {  // test_4_6.xml with its models and textures dropped on the page
      add("scene-dropped", "index.html?ui=0", true);
      nlohmann::json files = {"scenes/test_4_6.xml"};
      for (const auto& e : fs::directory_iterator(folder_))
        if (const std::string f = e.path().filename().string(); f.ends_with(".3d") || f.ends_with(".3d.indexed") || f.ends_with(".jpg"))
          files.push_back("scenes/" + f);
      jobs.back()["drop"] = files;
      add("folder-dropped", "index.html?ui=0", true);  // the same files as a folder inside a folder
      jobs.back()["drop"] = files;
      jobs.back()["drop_folder"] = "lab/test_4_6";
    }
    if (!find("test_2_4").name.empty()) {
      add("edited", scene_page("test_2_4.xml", 0), false);
      jobs.back()["edits"] = {
          {{"from", R"(<translate x="0" y="1" z="0" />)"}, {"to", R"(<translate x="0" y="1.2" z="0" />)"},
           {"screenshot", browser_png("edited-moved")}},
          {{"from", "<models>"}, {"to", R"(<models><model file="no_such_model.3d" />)"},
           {"screenshot", browser_png("edited-broken")}}};
      // The engine's message for that broken edit, read where the page read it (beside its models).
      std::string xml = cg::read_file(find("test_2_4").scene);
      for (const auto& e : jobs.back()["edits"]) {
        const std::string from = e["from"], to = e["to"];
        xml.replace(xml.find(from), from.size(), to);
      }
      fs::create_directories(folder_ + "/edit-check");
      std::ofstream(folder_ + "/edit-check/test_2_4.xml") << xml;
      for (const auto& f : fs::directory_iterator(folder_))
        if (f.path().extension() == ".3d") fs::copy_file(f.path(), folder_ + "/edit-check/" + f.path().filename().string());
      edit_error_ = engine_error({CG_ENGINE_EXE, "test_2_4.xml", "--export", "x.glb"}, folder_ + "/edit-check");
    }
  }

  static void scene_skip_check() {
    if (!module_skip_.empty()) CG_SKIP_MISSING(module_skip_);
  }

  static const nlohmann::json& result(const std::string& key) { return results_.at(job_of_.at(key)); }

  static std::string log_of(const nlohmann::json& r) {
    std::string text;
    for (const auto& line : r["log"]) text += "  " + line.get<std::string>() + "\n";
    return text;
  }

  // The browser's frame `key` against the engine's frame `engine` (a case's own, or a variant),
  // judged by case `c`'s rule; recorded in the table. Writes both and a diff picture under
  // <build>/test-output/browser/ when `expect_pass` and it fails.
  static bool matches(const std::string& key, const std::string& engine, const Case& c, double t,
                      const std::string& label, bool expect_pass) {
    const nlohmann::json& r = result(key);
    const std::string title = r["title"];
    const bool shown = title == "ready" || title.ends_with(" — cg-toolchain viewer");
    EXPECT_TRUE(shown) << r["page"] << ": " << title << "\n" << log_of(r);
    if (!shown) return false;
    const cg::Image browser = cg::read_image(browser_png(key)), drawn = cg::read_image(engine);
    const Score s = score(browser, drawn);
    char row[200];
    std::snprintf(row, sizeof row, "%-28s %6g %12.4f %11.2f %10.4f %7.2f %8.1f", label.c_str(), t, s.iou, s.colour,
                  s.differing, s.blocks, r["seconds"].get<double>());
    table_.push_back(row);
    const bool ok = passes(s, c);
    if (ok != expect_pass) {
      const fs::path out = fs::path(cg::test::binary_dir()) / "test-output" / "browser";
      fs::create_directories(out);
      cg::write_png((out / (label + "-browser.png")).string(), browser);
      cg::write_png((out / (label + "-engine.png")).string(), drawn);
      cg::write_png((out / (label + "-diff.png")).string(), cg::test::diff_image(browser, drawn));
      std::printf("%s: %s; images in %s\n", label.c_str(), describe(s).c_str(), out.string().c_str());
    }
    return ok;
  }

  static void check_case(const std::string& name) {
    const Case& c = find(name);
    if (c.name.empty()) CG_SKIP_MISSING(std::string("the staff's scenes are not at ") + cg::test::official_dir());
    EXPECT_TRUE(matches(name, engine_png(name, c.t), c, c.t, name, true))
        << name << " at t = " << c.t << " does not match the engine's frame (the table below)";
  }

  // Files dropped on the page (job `key`) show `shown` in the title and test_4_6's engine frame.
  static void check_dropped(const std::string& key, const std::string& shown, const std::string& label) {
    const Case& c = find("test_4_6");
    if (c.name.empty()) CG_SKIP_MISSING(std::string("the staff's scenes are not at ") + cg::test::official_dir());
    const nlohmann::json& r = result(key);
    ASSERT_EQ(r["title"], shown + " — cg-toolchain viewer") << log_of(r);
    EXPECT_TRUE(matches(key, engine_png("test_4_6", 0.0), c, 0.0, label, true));
  }

  // The comparison bites: `variant`'s engine frame must fail against case `name`'s browser frame.
  static void check_fails(const std::string& name, const std::string& variant, double t) {
    const Case& c = find(name);
    if (c.name.empty()) CG_SKIP_MISSING(std::string("the staff's scenes are not at ") + cg::test::official_dir());
    EXPECT_FALSE(matches(name, engine_png(variant, t), c, t, variant, false))
        << variant << " passes against " << name << "'s browser frame: the comparison does not bite";
  }

  static constexpr const char* kLenientScenes[] = {"decimal_commas", "bright_colours", "light_spellings",
                                                   "missing_closing_tag", "placeholders"};

  static std::string folder_;
  static std::string skip_reason_;
  static std::string module_skip_;
  static std::map<std::string, std::vector<std::string>> engine_warnings_;
  static std::string strict_error_, broken_error_, edit_error_;
  static std::vector<Case> cases_;
  static nlohmann::json results_;
  static std::map<std::string, std::size_t> job_of_;
  static std::vector<std::string> table_;
};

std::string Browser::folder_;
std::string Browser::skip_reason_;
std::string Browser::module_skip_;
std::map<std::string, std::vector<std::string>> Browser::engine_warnings_;
std::string Browser::strict_error_, Browser::broken_error_, Browser::edit_error_;
std::vector<Case> Browser::cases_;
nlohmann::json Browser::results_;
std::map<std::string, std::size_t> Browser::job_of_;
std::vector<std::string> Browser::table_;

TEST_F(Browser, solar_demo_at_30_s) { check_case("solar"); }
TEST_F(Browser, staff_test_2_4_nested_transforms) { check_case("test_2_4"); }
TEST_F(Browser, staff_test_3_1_aligned_path_at_7_5_s) { check_case("test_3_1"); }
TEST_F(Browser, staff_test_4_3_two_point_lights_specular) { check_case("test_4_3"); }
TEST_F(Browser, staff_test_4_5_spot_light) { check_case("test_4_5"); }
TEST_F(Browser, staff_test_4_6_textures) { check_case("test_4_6"); }

TEST_F(Browser, one_frame_later_fails_it) {
  check_fails("solar", "solar", 30.0 + kFrame);
  check_fails("test_3_1", "test_3_1", 7.5 + kFrame);
}

TEST_F(Browser, a_model_moved_by_two_pixels_fails_it) {
  check_fails("test_2_4", "test_2_4-moved", 0.0);
  check_fails("test_4_3", "test_4_3-moved", 0.0);
  check_fails("test_4_6", "test_4_6-moved", 0.0);
}

TEST_F(Browser, a_colour_10_levels_off_fails_it) {
  check_fails("test_4_3", "test_4_3-blue-off", 0.0);
  check_fails("test_4_3", "test_4_3-yellow-off", 0.0);
}

// three.js's physically based look (look=three) draws the same geometry; its colours are not the
// engine's (sRGB output, no ambient term, lights that fall off with distance): the table shows
// by how much.
TEST_F(Browser, three_js_look_has_the_same_coverage) {
  for (const char* name : {"test_4_3", "test_4_6"}) {
    const Case& c = find(name);
    if (c.name.empty()) CG_SKIP_MISSING(std::string("the staff's scenes are not at ") + cg::test::official_dir());
    const std::string key = std::string(name) + "-three";
    const nlohmann::json& r = result(key);
    ASSERT_EQ(r["title"], "ready") << r["page"] << ":\n" << log_of(r);
    const Score s = score(cg::read_image(browser_png(key)), cg::read_image(engine_png(name, 0.0)));
    char row[200];
    std::snprintf(row, sizeof row, "%-28s %6g %12.4f %11.2f %10.4f %7.2f %8.1f", key.c_str(), 0.0, s.iou, s.colour,
                  s.differing, s.blocks, r["seconds"].get<double>());
    table_.push_back(row);
    EXPECT_GE(s.iou, kMinCoverageIoU) << key << ": " << describe(s);
  }
}

TEST_F(Browser, a_missing_file_is_an_error_in_the_title) {
  const std::string title = result("missing-file")["title"];
  EXPECT_TRUE(title.starts_with("error: ")) << title;
  EXPECT_NE(title.find("no_such_file.glb"), std::string::npos) << title;
  EXPECT_NE(title.find("404"), std::string::npos) << title;
}

TEST_F(Browser, a_bad_time_parameter_is_an_error_in_the_title) {
  EXPECT_EQ(result("bad-time")["title"], "error: t=soon is not a number");
}

// Dropping a .gltf with its .bin and images on the page (no src=) opens it as a URL would.
TEST_F(Browser, a_dropped_gltf_with_its_files_opens) {
  check_dropped("dropped", "test_4_6.gltf", "test_4_6 dropped as .gltf");
}

// The page reads each scene itself (?scene=, the engine's code in WebAssembly) and draws the
// engine's frame, by the same thresholds as the export's .glb.
TEST_F(Browser, scene_read_in_the_page_solar_demo_at_30_s) {
  scene_skip_check();
  const Case& c = find("solar");
  EXPECT_TRUE(matches("solar-scene", engine_png("solar", c.t), c, c.t, "solar ?scene=", true));
}

TEST_F(Browser, scene_read_in_the_page_staff_scenes_of_phases_2_3_4) {
  scene_skip_check();
  if (find("test_2_4").name.empty()) CG_SKIP_MISSING(std::string("the staff's scenes are not at ") + cg::test::official_dir());
  for (const char* name : {"test_2_4", "test_3_1", "test_4_3", "test_4_5", "test_4_6"}) {
    const Case& c = find(name);
    EXPECT_TRUE(matches(c.name + "-scene", engine_png(c.name, c.t), c, c.t, c.name + " ?scene=", true))
        << name << " read by the page does not match the engine's frame (the table below)";
  }
}

TEST_F(Browser, scene_read_in_the_page_one_frame_later_fails_it) {
  scene_skip_check();
  const Case& c = find("solar");
  EXPECT_FALSE(matches("solar-scene", engine_png("solar", c.t + kFrame), c, c.t + kFrame, "solar ?scene= +1 frame", false));
}

TEST_F(Browser, scene_read_in_the_page_lists_the_engines_warnings) {
  scene_skip_check();
  for (const char* name : kLenientScenes) {
    const nlohmann::json& r = result(std::string("lenient-") + name);
    ASSERT_EQ(r["title"], "ready") << r["page"] << ":\n" << log_of(r);
    EXPECT_FALSE(engine_warnings_.at(name).empty()) << name;
    EXPECT_EQ(r["warnings"].get<std::vector<std::string>>(), engine_warnings_.at(name)) << name;
  }
}

TEST_F(Browser, scene_read_in_the_page_with_strict_1_refuses_as_engine_strict) {
  scene_skip_check();
  EXPECT_EQ(result("lenient-strict")["title"], "error: " + strict_error_);
}

TEST_F(Browser, a_broken_scene_read_in_the_page_shows_the_engines_file_line_message) {
  scene_skip_check();
  EXPECT_TRUE(broken_error_.starts_with("broken.xml:4: ")) << broken_error_;
  EXPECT_EQ(result("broken")["title"], "error: " + broken_error_);
}

// OBJ without assimp: the page's own OBJ reader draws what the engine draws through assimp, and
// says that the material library was not read.
TEST_F(Browser, an_obj_model_read_in_the_page_draws_as_the_engine_draws_it) {
  scene_skip_check();
  const Case& c = find("obj_box");
  EXPECT_TRUE(matches("obj_box-scene", engine_png("obj_box", 0.0), c, 0.0, "obj_box ?scene=", true));
  const std::vector<std::string> warnings = result("obj_box-scene")["warnings"].get<std::vector<std::string>>();
  ASSERT_EQ(warnings.size(), 1u) << log_of(result("obj_box-scene"));
  EXPECT_NE(warnings[0].find("its materials (mtllib, usemtl) are not read by the web page"), std::string::npos) << warnings[0];
  EXPECT_TRUE(warnings[0].starts_with("obj_box.xml:17: ")) << warnings[0];
}

TEST_F(Browser, an_obj_model_exported_by_the_engine_opens_in_the_page) { check_case("obj_box"); }

TEST_F(Browser, a_ply_model_read_in_the_page_says_assimp_is_not_there) {
  scene_skip_check();
  const std::string title = result("imported")["title"];
  EXPECT_TRUE(title.starts_with("error: imported.xml:76: ")) << title;
  EXPECT_NE(title.find("assimp, which the web page does not hold"), std::string::npos) << title;
}

// Dropping a scene with its models and textures (no scene=) reads and draws it as a URL would.
TEST_F(Browser, a_dropped_scene_with_its_files_is_read_in_the_page) {
  scene_skip_check();
  check_dropped("scene-dropped", "test_4_6.xml", "test_4_6.xml dropped");
}

// A dropped folder (the scene's folder inside another) is walked through the entries the browser
// gives for it, and its scene read and drawn as the dropped files are.
TEST_F(Browser, a_dropped_folder_holding_a_scene_is_read_in_the_page) {
  scene_skip_check();
  check_dropped("folder-dropped", "test_4_6.xml", "test_4_6 folder dropped");
}

// An edit in the editor pane redraws (the engine's frame of the edited scene, not the old one),
// keeping the camera and time; a broken edit shows the engine's message and keeps the picture.
TEST_F(Browser, an_edit_in_the_editor_pane_changes_the_picture) {
  scene_skip_check();
  const Case& c = find("test_2_4");
  if (c.name.empty()) CG_SKIP_MISSING(std::string("the staff's scenes are not at ") + cg::test::official_dir());
  const nlohmann::json& r = result("edited");
  ASSERT_EQ(r["title"], "ready") << log_of(r);
  ASSERT_EQ(r["edits"].size(), 2u) << log_of(r);
  const nlohmann::json& moved = r["edits"][0];
  ASSERT_EQ(moved["title"], "ready") << log_of(r);
  // Timed, not judged (tests assert no wall-clock times): docs/web.md has the figures.
  std::printf("edit redrawn in %.2f s (including the editor's 0.25 s pause)\n", moved["seconds"].get<double>());
  const cg::Image after = cg::read_image(browser_png("edited-moved"));
  EXPECT_TRUE(passes(score(after, cg::read_image(engine_png("test_2_4-moved", 0))), c)) << "the edit is not drawn";
  EXPECT_FALSE(passes(score(after, cg::read_image(engine_png("test_2_4", 0))), c)) << "the picture did not change";
  const nlohmann::json& broken = r["edits"][1];
  EXPECT_EQ(broken["title"], "error: " + edit_error_);
  EXPECT_TRUE(edit_error_.starts_with("test_2_4.xml:")) << edit_error_;
  // The last good picture stays (below the message, three lines at the top at this width).
  const cg::Image kept = cg::read_image(browser_png("edited-broken"));
  const Score s = score(below(kept, 100), below(after, 100));
  EXPECT_GE(s.iou, 0.999) << describe(s);
  EXPECT_LE(s.colour, 0.01) << describe(s);
}

}  // namespace
