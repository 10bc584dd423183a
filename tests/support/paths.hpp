#pragma once
// Where tests find the project's files, the build's outputs and the staff's scenes.
#include <string>

namespace cg::test {

std::string source_dir();    // the project's root
std::string binary_dir();    // the build folder
std::string official_dir();  // ../shared/official (may not exist outside CI)
bool official_available();   // true when official_dir() holds phase_1 .. phase_4

// A fresh empty folder under the build folder, private to this process (tests of one suite run
// in parallel processes); removed and recreated on each call with the same name.
std::string scratch_dir(const std::string& name);

}  // namespace cg::test
