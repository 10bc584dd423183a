#pragma once
// XML's space and name characters, as the scene pre-passes (xml_repair, xml_limits) read tags:
// ASCII letters, '_', ':' and any byte from 0x80 start a name; digits, '-' and '.' continue it.
namespace cg::scene::xml {

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

inline bool is_name_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' ||
         static_cast<unsigned char>(c) >= 0x80;
}

inline bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }

}  // namespace cg::scene::xml
