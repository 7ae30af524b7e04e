// The line-reader toolkit of the mesh readers (hydra/io/line_reader.hpp):
// lines and tokens, errors at file:line:column, data lines, typed tokens.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "hydra/error.hpp"
#include "hydra/io/line_reader.hpp"

using hydra::text::Expected;
using hydra::text::LineReader;

namespace {

// The InputError `f` throws: its location and message.
template <class F>
hydra::InputError error_of(F&& f) {
  try {
    f();
  } catch (const hydra::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return hydra::InputError("none");
}

const Expected kInteger{.number = "not an integer", .missing = ", expected a count"};
const Expected kReal{.number = "not a number", .finite = "not finite; fix it"};

}  // namespace

TEST(LineReader, SplitsLinesAndTokensWithTheirColumns) {
  const LineReader r("m.txt", "a b\r\n\n\t c,d\n");
  ASSERT_EQ(r.size(), 3u);  // the last line end ends a line, it starts none
  EXPECT_EQ(r.label(), "m.txt");
  EXPECT_EQ(r.line(0), "a b");  // without the DOS line end
  EXPECT_TRUE(r.tokens(1).empty());
  ASSERT_EQ(r.tokens(2).size(), 2u);
  EXPECT_EQ(r.tokens(2)[0].text, "c");
  EXPECT_EQ(r.tokens(2)[0].column, 3);
  EXPECT_EQ(r.tokens(2)[1].text, "d");
  EXPECT_EQ(r.tokens(2)[1].column, 5);
  EXPECT_EQ(LineReader("e", "").size(), 0u);
}

TEST(LineReader, FailNamesTheFileLineAndColumn) {
  const LineReader r("dir/m.gdf", "x\n");
  const auto e = error_of([&] { r.fail(3, 7, "what is wrong; what to do"); });
  EXPECT_EQ(e.where().file, "dir/m.gdf");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 7);
  EXPECT_EQ(std::string(e.what()), "dir/m.gdf:3:7: what is wrong; what to do");
  EXPECT_EQ(std::string(error_of([&] { r.fail(0, 0, "no place"); }).what()), "dir/m.gdf: no place");
}

TEST(LineReader, NextDataSkipsBlankLines) {
  const LineReader r("m", "x\n\n \t \ny\n");
  EXPECT_EQ(r.next_data(0), 0u);
  EXPECT_EQ(r.next_data(1), 3u);
  EXPECT_EQ(r.next_data(4), r.size());  // past the end: none
  EXPECT_FALSE(r.is_data(2));
}

TEST(LineReader, NextDataSkipsCommentLinesAsTheFormatDefinesThem) {
  const std::string content = "# title\n1 2\n  #indented too\n3 # not a comment after data\n";
  const LineReader with("m", content, "#");
  EXPECT_EQ(with.next_data(0), 1u);
  EXPECT_EQ(with.next_data(2), 3u);
  EXPECT_FALSE(with.is_data(2));
  EXPECT_EQ(with.tokens(3).size(), 7u);    // the rest of a data line is the reader's to judge
  const LineReader without("m", content);  // a format without comments: every token is data
  EXPECT_EQ(without.next_data(0), 0u);
}

TEST(LineReader, IntegersAndTheirErrorsAtTheToken) {
  const LineReader r("m.pnl", "NPAN 12\n+7 -3 x 1.5 99999999999999999999\n");
  EXPECT_EQ(r.integer(0, 1, "NPAN", kInteger), 12);
  EXPECT_EQ(r.integer(1, 0, "a", kInteger), 7);  // a leading '+' as Fortran reads it
  EXPECT_EQ(r.integer(1, 1, "a", kInteger), -3);
  auto e = error_of([&] { r.integer(1, 2, "the node id", kInteger); });
  EXPECT_EQ(std::string(e.what()), "m.pnl:2:7: the node id is 'x', not an integer");
  e = error_of([&] { r.integer(1, 3, "the node id", kInteger); });
  EXPECT_EQ(e.where().column, 9);                         // 1.5 is a number, not an integer
  e = error_of([&] { r.integer(1, 4, "n", kInteger); });  // beyond long long
  EXPECT_EQ(std::string(e.what()), "m.pnl:2:13: n is '99999999999999999999', not an integer");
  e = error_of([&] { r.integer(0, 2, "NNODE", kInteger); });
  EXPECT_EQ(std::string(e.what()), "m.pnl:1: NNODE is missing, expected a count");  // column 0: no token
  e = error_of([&] { r.integer(0, 2, "NNODE", {.number = "not an integer"}); });
  EXPECT_EQ(std::string(e.what()), "m.pnl:1: NNODE is missing");
}

TEST(LineReader, RealsAsFortranWritesThem) {
  const LineReader r("m", "1.0D+00 2.5e-3 +3 -0 1e-999 .5 7\n");
  EXPECT_EQ(r.real(0, 0, "x", kReal), 1.0);
  EXPECT_EQ(r.real(0, 1, "x", kReal), 2.5e-3);
  EXPECT_EQ(r.real(0, 2, "x", kReal), 3.0);
  EXPECT_EQ(r.real(0, 3, "x", kReal), 0.0);
  EXPECT_TRUE(std::signbit(r.real(0, 3, "x", kReal)));
  EXPECT_EQ(r.real(0, 4, "x", kReal), 0.0);  // an underflow is 0, as Fortran reads it
  EXPECT_EQ(r.real(0, 5, "x", kReal), 0.5);
  EXPECT_EQ(r.real(0, 6, "x", kReal), 7.0);  // an integer is a real
}

TEST(LineReader, RealsThatAreNotNumbersOrNotFinite) {
  const LineReader r("m", "1..2 +-1 nan inf -1e999 1e999 abc\n");
  EXPECT_EQ(std::string(error_of([&] { r.real(0, 0, "z", kReal); }).what()), "m:1:1: z is '1..2', not a number");
  EXPECT_EQ(std::string(error_of([&] { r.real(0, 1, "z", kReal); }).what()), "m:1:6: z is '+-1', not a number");
  for (std::size_t k : {2u, 3u, 4u, 5u})  // NaN, infinities and overflows alike
    EXPECT_NE(std::string(error_of([&] { r.real(0, k, "z", kReal); }).what()).find("', not finite; fix it"),
              std::string::npos);
  EXPECT_EQ(std::string(error_of([&] { r.real(0, 2, "z", {.number = "expected a length"}); }).what()),
            "m:1:10: z is 'nan', expected a length");  // no `finite` wording: the `number` one
  EXPECT_EQ(std::string(error_of([&] { r.real(0, 6, "z", kReal); }).what()), "m:1:31: z is 'abc', not a number");
  EXPECT_EQ(std::string(error_of([&] { r.real(0, 9, "z", kReal); }).what()), "m:1: z is missing");
}
