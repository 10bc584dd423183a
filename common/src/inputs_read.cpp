// The record of files a program read (cg/input_file.hpp, record_inputs_read).
#include <sys/stat.h>

#include <atomic>
#include <map>
#include <mutex>
#include <utility>

#include "cg/input_file.hpp"
#include "cg/text.hpp"
#include "inputs_read.hpp"

namespace cg {

namespace {

std::atomic<bool> recording{false};

// (device, inode) -> the role and name the file was first read under.
struct Record {
  std::mutex lock;
  std::map<std::pair<unsigned long long, unsigned long long>, std::string> roles;
};

Record& record() {
  static Record r;
  return r;
}

}  // namespace

void record_inputs_read() { recording = true; }

std::string input_read_as(const std::string& path) {
  if (!recording) return {};
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return {};
  Record& r = record();
  const std::lock_guard<std::mutex> hold(r.lock);
  const auto it = r.roles.find({static_cast<unsigned long long>(info.st_dev), static_cast<unsigned long long>(info.st_ino)});
  return it == r.roles.end() ? std::string() : it->second;
}

namespace detail {

void note_input_read(unsigned long long device, unsigned long long inode, const std::string& path,
                     std::string_view what) {
  if (!recording) return;
  Record& r = record();
  const std::lock_guard<std::mutex> hold(r.lock);
  r.roles.try_emplace({device, inode}, "the " + std::string(what) + " " + shown_path(path));
}

}  // namespace detail

}  // namespace cg
