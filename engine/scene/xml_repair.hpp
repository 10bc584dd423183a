#pragma once
// A pre-pass that mends the mistakes real staff files of 2021/22 contain, so that tinyxml2 can
// read them:
//  - an empty tag `<>` (phase-4 files start `<world> <>`): blanked out;
//  - attribute values without quotes (`angle=-90`, `<up x=0 y=1, z=0 />`): quoted, and a stray
//    comma between attributes blanked out;
//  - attribute values in typographic quotes, as a word processor writes them (the 2021/22 syntax
//    sheet's `file=”sphere.3d”`; also “ „ ‘ ’ ″ « », closed by any of them or a plain quote on
//    the same line): put in plain quotes.
// Contract: the output has exactly the input's newlines, so every line number tinyxml2 reports
// is the line of the original file. Comments, CDATA, declarations and processing instructions
// are copied untouched (a commented-out `<!--rotate angle=-90 ...-->` stays a comment). Anything
// the pass does not recognise is copied as it is, for tinyxml2 to judge.
#include <string>
#include <string_view>
#include <vector>

namespace cg::scene {

struct XmlRepair {
  int line = 0;       // 1-based line of the original text
  std::string what;   // e.g. `empty tag <> ignored`
};

struct RepairedXml {
  std::string text;
  std::vector<XmlRepair> repairs;  // in text order
};

RepairedXml repair_xml(std::string_view text);

}  // namespace cg::scene
