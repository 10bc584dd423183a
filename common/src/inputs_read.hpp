#pragma once
// Internal to input_file.cpp and inputs_read.cpp: how InputFile tells the record of files read
// (cg/input_file.hpp, record_inputs_read) about each file it opened.
#include <string>
#include <string_view>

namespace cg::detail {

// Remembers the file (device, inode) opened as `path` in the role `what`, when recording is on.
void note_input_read(unsigned long long device, unsigned long long inode, const std::string& path,
                     std::string_view what);

}  // namespace cg::detail
