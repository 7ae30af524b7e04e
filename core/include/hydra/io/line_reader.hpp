#pragma once
// A text file as its line-oriented readers take it apart (the mesh readers
// gdf, hams, nemoh, stl, gmsh): its lines, each line's tokens (text.hpp's
// tokenize: blanks, tabs or commas), errors located at file:line:column, and
// the numbers of a line read with their errors worded by the format's reader.
// One toolkit, so that every reader accepts and refuses numbers alike and
// names the same place for the same mistake.
//
// Line indices are 0-based, as in a vector; the line numbers of errors are
// 1-based, as editors show them (fail()).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "hydra/io/text.hpp"

namespace hydra::text {

// What a typed accessor says of a bad token: "<name> is '<token>', <number>"
// when it is not a number of the kind asked for, "<name> is '<token>',
// <finite>" when a real is NaN, infinite or beyond double range (empty: as
// <number>), and "<name> is missing<missing>" when the line has no such token.
// Each reader keeps its wording (its error messages are part of its tests).
struct Expected {
  std::string_view number;
  std::string_view finite = {};
  std::string_view missing = {};
};

class LineReader {
 public:
  // `label` names the content in errors (the file's path). A line whose first
  // token starts with `comment` (when not empty) is a comment, not data.
  LineReader(std::string label, const std::string& content, std::string comment = {});

  const std::string& label() const { return label_; }
  std::size_t size() const { return lines_.size(); }
  const std::string& line(std::size_t i) const { return lines_[i]; }
  const std::vector<Token>& tokens(std::size_t i) const { return tokens_[i]; }

  // Whether line i holds data: a token, and not a comment.
  bool is_data(std::size_t i) const;
  // The first data line at or after i; size() if there is none.
  std::size_t next_data(std::size_t i) const;

  // hydra::InputError at label:line:column (`line` 1-based; 0 for either:
  // not known).
  [[noreturn]] void fail(std::size_t line, int column, const std::string& message) const;

  // Token k of line i as an integer, or an InputError at line i + 1 (at the
  // token's column; column 0 for a missing token) worded by `expected`.
  long long integer(std::size_t i, std::size_t k, std::string_view name, const Expected& expected) const;
  // Token k of line i as a finite real (Fortran forms: parse_real), likewise.
  double real(std::size_t i, std::size_t k, std::string_view name, const Expected& expected) const;

 private:
  const Token& token(std::size_t i, std::size_t k, std::string_view name, const Expected& expected) const;
  [[noreturn]] void fail_at(std::size_t i, const Token& token, std::string_view name, std::string_view what) const;

  std::string label_;
  std::string comment_;
  std::vector<std::string> lines_;
  std::vector<std::vector<Token>> tokens_;
};

}  // namespace hydra::text
