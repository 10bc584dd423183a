#pragma once
// Errors a user can cause (bad files, bad arguments). Every one carries its place so the message
// reads `file:line: what is wrong`; line 0 means "the file as a whole". The file name is shown
// through cg::shown_path (escaped, long names cut), so a place is always short and one line.
#include <stdexcept>
#include <string>

namespace cg {

struct SourcePos {
  std::string file;
  int line = 0;

  std::string str() const;
};

class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& message) : std::runtime_error(message) {}
  UserError(const SourcePos& where, const std::string& what)
      : std::runtime_error(where.str() + ": " + what), where_(where), what_(what) {}

  const SourcePos& where() const { return where_; }
  // The message without its place.
  const std::string& bare() const { return what_; }

 private:
  SourcePos where_;
  std::string what_;
};

}  // namespace cg
