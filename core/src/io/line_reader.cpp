#include "hydra/io/line_reader.hpp"

#include <cmath>

#include "hydra/error.hpp"

namespace hydra::text {

LineReader::LineReader(std::string label, const std::string& content, std::string comment)
    : label_(std::move(label)), comment_(std::move(comment)), lines_(split_lines(content)) {
  tokens_.reserve(lines_.size());
  for (const auto& line : lines_) tokens_.push_back(tokenize(line));
}

bool LineReader::is_data(std::size_t i) const {
  const auto& t = tokens_[i];
  return !t.empty() && (comment_.empty() || !t.front().text.starts_with(comment_));
}

std::size_t LineReader::next_data(std::size_t i) const {
  while (i < lines_.size() && !is_data(i)) ++i;
  return i;
}

void LineReader::fail(std::size_t line, int column, const std::string& message) const {
  throw InputError(SourceLocation{label_, static_cast<int>(line), column}, message);
}

const Token& LineReader::token(std::size_t i, std::size_t k, std::string_view name, const Expected& expected) const {
  const auto& t = tokens_[i];
  if (k >= t.size()) fail(i + 1, 0, std::string(name) + " is missing" + std::string(expected.missing));
  return t[k];
}

void LineReader::fail_at(std::size_t i, const Token& token, std::string_view name, std::string_view what) const {
  fail(i + 1, token.column, std::string(name) + " is '" + token.text + "', " + std::string(what));
}

long long LineReader::integer(std::size_t i, std::size_t k, std::string_view name, const Expected& expected) const {
  const Token& t = token(i, k, name, expected);
  const auto v = parse_integer(t.text);
  if (!v) fail_at(i, t, name, expected.number);
  return *v;
}

double LineReader::real(std::size_t i, std::size_t k, std::string_view name, const Expected& expected) const {
  const Token& t = token(i, k, name, expected);
  const auto v = parse_real(t.text);
  if (!v) fail_at(i, t, name, expected.number);
  if (!std::isfinite(*v)) fail_at(i, t, name, expected.finite.empty() ? expected.number : expected.finite);
  return *v;
}

}  // namespace hydra::text
