#pragma once
// Reading the text files of Fortran codes (WAMIT, HAMS, NEMOH): lines,
// blank-separated tokens with their columns, and reals as list-directed
// READ takes them ('D' exponents, a leading '+'). Shared by every reader so
// that they accept and refuse the same things.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hydra::text {

struct Token {
  std::string text;
  int column = 0;  // 1-based
};

// Values separated by blanks, tabs or commas, as a Fortran list-directed READ.
std::vector<Token> tokenize(std::string_view line);

// The lines of `content` without their line ends ('\n' or "\r\n").
std::vector<std::string> split_lines(const std::string& content);

// A real as Fortran may write it ("-1.5", "2.0E+01", "1.0D+00", "+3").
// nullopt if not a number; NaN/inf and values beyond double range (as
// infinity, or 0 for an underflow) are returned so that callers can say
// "not finite" rather than "not a number".
std::optional<double> parse_real(std::string_view text);
std::optional<long long> parse_integer(std::string_view text);
inline bool is_number(const Token& t) { return parse_real(t.text).has_value(); }

// The whole file; hydra::InputError naming it if it is missing, a
// directory or unreadable. `what` names the file's role ("mesh file").
std::string read_file(const std::filesystem::path& file, const std::string& what);

// Writes `content` byte for byte ('\n' line ends on every platform):
// hydra::InputError naming the file if it cannot be opened, hydra::Error if
// writing fails. `what` names the content ("mesh").
void write_file(const std::filesystem::path& file, const std::string& content, const std::string& what);

}  // namespace hydra::text
