#pragma once
// Small, fast text helpers shared by every parser: number parsing without locale or iostreams.
#include <optional>
#include <string>
#include <string_view>

namespace cg {

// A finite float, the whole of `s` (no spaces); nullopt for anything else, NaN and inf included.
std::optional<float> parse_float(std::string_view s);
std::optional<double> parse_double(std::string_view s);
// A decimal integer, the whole of `s`; nullopt on junk or overflow.
std::optional<long long> parse_int(std::string_view s);

std::string_view trim(std::string_view s);
// Lower-cased ASCII copy.
std::string to_lower(std::string_view s);
bool iequals(std::string_view a, std::string_view b);
// `"value"` quoted for messages, with control characters escaped and long values cut.
std::string quoted(std::string_view value);

// A size for messages: "512 bytes", "6.1 KiB", "31.3 MiB".
std::string human_bytes(double bytes);

// Reads a whole file; throws UserError naming the path when it cannot.
std::string read_file(const std::string& path);

}  // namespace cg
