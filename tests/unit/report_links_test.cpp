// The report and the user documentation link only to files that exist: every image
// (`![..](x.png)`, `<img src="x.png">`) and every relative link (`[..](../common/src/patch.cpp)`)
// in report/README.md, README.md and docs/*.md, resolved against the Markdown file's folder.
// Code blocks and code spans are skipped; web addresses and in-page anchors are not checked. Regenerate the figures with
// report/make-figures.sh.
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;

struct Link {
  std::string target;
  bool image = false;
  int line = 0;
};

std::vector<Link> links_in(const fs::path& markdown) {
  std::ifstream in(markdown);
  std::vector<Link> out;
  const std::regex md_link(R"((!?)\[[^\]]*\]\(([^)\s]+)(?:\s+"[^"]*")?\))");
  const std::regex img_tag(R"re(<img[^>]*\ssrc="([^"]+)")re");
  std::string line;
  int number = 0;
  bool in_code = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("```", 0) == 0) in_code = !in_code;
    if (in_code) continue;
    line = std::regex_replace(line, std::regex("`[^`]*`"), "``");  // code spans are not links
    for (std::sregex_iterator it(line.begin(), line.end(), md_link), end; it != end; ++it)
      out.push_back({(*it)[2].str(), (*it)[1].length() > 0, number});
    for (std::sregex_iterator it(line.begin(), line.end(), img_tag), end; it != end; ++it)
      out.push_back({(*it)[1].str(), true, number});
  }
  return out;
}

bool is_local(const std::string& target) {
  return !(target.empty() || target[0] == '#' || target.find("://") != std::string::npos ||
           target.rfind("mailto:", 0) == 0);
}

// Reports every link of `markdown` that points at nothing; returns the images it links.
std::set<fs::path> check_links(const fs::path& markdown) {
  std::set<fs::path> images;
  EXPECT_TRUE(fs::exists(markdown)) << markdown;
  for (const Link& link : links_in(markdown)) {
    if (!is_local(link.target)) continue;
    const std::string file = link.target.substr(0, link.target.find('#'));
    const fs::path resolved = fs::weakly_canonical(markdown.parent_path() / file);
    EXPECT_TRUE(fs::exists(resolved)) << markdown.filename().string() << ":" << link.line << ": "
                                      << (link.image ? "image " : "link ") << link.target
                                      << " does not exist (report/make-figures.sh makes the figures)";
    if (link.image) images.insert(resolved);
  }
  return images;
}

const fs::path root() { return fs::path(cg::test::source_dir()); }

TEST(ReportLinks, every_image_and_file_the_report_links_exists) {
  const auto images = check_links(root() / "report" / "README.md");
  EXPECT_GE(images.size(), 10u) << "the report shows the engine's renders and the benchmark plots";
}

TEST(ReportLinks, every_committed_figure_is_shown_by_the_report_or_the_readme) {
  std::set<fs::path> shown = check_links(root() / "report" / "README.md");
  for (const fs::path& p : check_links(root() / "README.md")) shown.insert(p);
  for (const auto& entry : fs::directory_iterator(root() / "report" / "figures")) {
    if (entry.path().extension() != ".png") continue;
    EXPECT_TRUE(shown.count(fs::weakly_canonical(entry.path())))
        << entry.path().filename().string() << " is in report/figures but nothing links it";
  }
}

TEST(ReportLinks, readme_shows_the_solar_system_and_links_the_report) {
  bool picture = false, report = false;
  for (const Link& link : links_in(root() / "README.md")) {
    if (link.image && link.target.find("solar") != std::string::npos) picture = true;
    if (!link.image && link.target.rfind("report/", 0) == 0) report = true;
  }
  EXPECT_TRUE(picture) << "README.md should show a picture of the solar system";
  EXPECT_TRUE(report) << "README.md should link the report";
  check_links(root() / "README.md");
}

TEST(ReportLinks, every_link_in_the_docs_exists) {
  for (const auto& entry : fs::directory_iterator(root() / "docs"))
    if (entry.path().extension() == ".md") check_links(entry.path());
}

}  // namespace
