#include "scene/xml_limits.hpp"

#include <algorithm>
#include <string_view>

#include "scene/xml_names.hpp"

namespace cg::scene {

using xml::is_name_char;
using xml::is_name_start;
using xml::is_space;

std::vector<DroppedAttributes> drop_excess_attributes(std::string& text, std::size_t max) {
  std::vector<DroppedAttributes> dropped;
  const std::size_t n = text.size();
  std::size_t pos = 0, counted_to = 0;
  int line = 1;
  auto skip_past = [&](std::size_t from, std::string_view end) {
    const std::size_t found = text.find(end, from);
    return found == std::string::npos ? n : found + end.size();
  };
  while (pos < n) {
    const std::size_t lt = text.find('<', pos);
    if (lt == std::string::npos) break;
    const std::string_view rest = std::string_view(text).substr(lt);
    if (rest.starts_with("<!--")) {
      pos = skip_past(lt + 4, "-->");
    } else if (rest.starts_with("<![CDATA[")) {
      pos = skip_past(lt + 9, "]]>");
    } else if (rest.starts_with("<?")) {
      pos = skip_past(lt + 2, "?>");
    } else if (rest.starts_with("<!") || rest.starts_with("</")) {
      pos = skip_past(lt + 2, ">");
    } else if (lt + 1 < n && is_name_start(text[lt + 1])) {
      std::size_t i = lt + 1;
      while (i < n && is_name_char(text[i])) ++i;
      const std::size_t name_end = i;
      std::size_t count = 0, first_dropped = 0, last_end = 0;
      for (;;) {
        while (i < n && is_space(text[i])) ++i;
        if (i >= n || !is_name_start(text[i])) break;  // '>', "/>", or something tinyxml2 will refuse
        const std::size_t attribute = i;
        while (i < n && is_name_char(text[i])) ++i;
        while (i < n && is_space(text[i])) ++i;
        if (i >= n || text[i] != '=') break;
        ++i;
        while (i < n && is_space(text[i])) ++i;
        if (i >= n || (text[i] != '"' && text[i] != '\'')) break;
        const std::size_t close = text.find(text[i], i + 1);
        if (close == std::string::npos) break;
        i = close + 1;
        if (++count == max + 1) first_dropped = attribute;
        if (count > max) last_end = i;
      }
      if (count > max) {
        line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(counted_to),
                                            text.begin() + static_cast<std::ptrdiff_t>(lt), '\n'));
        counted_to = lt;
        dropped.push_back({line, text.substr(lt + 1, std::min<std::size_t>(name_end - lt - 1, 200)), count});
        for (std::size_t k = first_dropped; k < last_end; ++k)
          if (text[k] != '\n') text[k] = ' ';
      }
      pos = i;
    } else {
      pos = lt + 1;
    }
  }
  return dropped;
}

}  // namespace cg::scene
