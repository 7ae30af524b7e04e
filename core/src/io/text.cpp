#include "hydra/io/text.hpp"

#include <charconv>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include "hydra/error.hpp"

namespace hydra::text {

namespace fs = std::filesystem;

namespace {

bool is_separator(char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '\v' || c == '\f'; }

// The token without the leading '+' that std::from_chars refuses; "" (not a
// number) if a second sign follows.
std::string without_plus(std::string_view text) {
  if (text.starts_with('+')) {
    text.remove_prefix(1);
    if (text.starts_with('+') || text.starts_with('-')) return {};
  }
  return std::string(text);
}

// What a number beyond double range stands for: 0 if its exponent is
// negative (underflow, as Fortran reads it), infinity otherwise.
double out_of_range_value(const std::string& s) {
  const std::size_t e = s.find_first_of("eE");
  const bool underflow = e != std::string::npos && e + 1 < s.size() && s[e + 1] == '-';
  const double magnitude = underflow ? 0.0 : std::numeric_limits<double>::infinity();
  return s[0] == '-' ? -magnitude : magnitude;
}

}  // namespace

std::vector<Token> tokenize(std::string_view line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_separator(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_separator(line[i])) ++i;
    if (i > start) tokens.push_back({std::string(line.substr(start, i - start)), static_cast<int>(start) + 1});
  }
  return tokens;
}

std::vector<std::string> split_lines(const std::string& content) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < content.size()) {
    std::size_t end = content.find('\n', start);
    if (end == std::string::npos) end = content.size();
    std::string line = content.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();  // DOS line ends (most WAMIT files)
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

std::optional<double> parse_real(std::string_view text) {
  std::string s = without_plus(text);
  if (s.empty()) return std::nullopt;
  for (char& c : s)
    if (c == 'd' || c == 'D') c = 'e';
  double value = 0.0;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, value);
  if (ptr != end) return std::nullopt;
  if (ec == std::errc::result_out_of_range) return out_of_range_value(s);
  if (ec != std::errc()) return std::nullopt;
  return value;
}

std::optional<long long> parse_integer(std::string_view text) {
  const std::string s = without_plus(text);
  if (s.empty()) return std::nullopt;
  long long value = 0;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::string read_file(const fs::path& file, const std::string& what) {
  const SourceLocation where{file.string()};
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (!fs::exists(status)) throw InputError(where, what + " not found; check the path and the working directory");
  if (fs::is_directory(status))
    throw InputError(where, "is a directory, not a " + what + "; give the path of the file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(where, what + " cannot be opened for reading; check its permissions");
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw InputError(where, what + " could not be read (I/O error)");
  return content.str();
}

void write_file(const fs::path& file, const std::string& content, const std::string& what) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out)
    throw InputError(SourceLocation{file.string()},
                     "cannot be opened for writing; check that its directory exists and is writable");
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw Error(file.string() + ": writing the " + what + " failed (disk full?)");
}

}  // namespace hydra::text
