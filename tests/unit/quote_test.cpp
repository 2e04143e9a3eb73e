// quote_input: what reaches the terminal from input is one line without
// control characters, capped in length, and quoting is idempotent.
#include <gtest/gtest.h>

#include "base/input_error.hpp"
#include "base/quote.hpp"

namespace pv {
namespace quote_test {
namespace {

TEST(QuoteInput, EscapesControlCharacters) {
  EXPECT_EQ(quote_input("a\nb"), "a\\x0ab");
  EXPECT_EQ(quote_input("\x1b]0;title\x07"), "\\x1b]0;title\\x07");
  EXPECT_EQ(quote_input(std::string_view("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(quote_input("tab\there\r\x7f"), "tab\\x09here\\x0d\\x7f");
}

TEST(QuoteInput, KeepsUtf8ButNotC1OrInvalidBytes) {
  EXPECT_EQ(quote_input("caf\xc3\xa9 \xe2\x82\xac"), "caf\xc3\xa9 \xe2\x82\xac");  // é, €
  EXPECT_EQ(quote_input("\xc2\x9b"
                        "31m"),
            "\\xc2\\x9b31m");                                 // U+009B CSI
  EXPECT_EQ(quote_input("\xe2\x80\xa8"), "\\xe2\\x80\\xa8");  // U+2028
  EXPECT_EQ(quote_input("\xc3("), "\\xc3(");                  // truncated sequence
  EXPECT_EQ(quote_input("\xc0\xaf"), "\\xc0\\xaf");           // overlong '/'
  EXPECT_EQ(quote_input("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
}

TEST(QuoteInput, CapsTheLengthAndIsIdempotent) {
  EXPECT_EQ(quote_input(std::string(500, 'a'), 10), std::string(10, 'a') + "...");
  const std::string once = quote_input("x\n\x1b\\y\xff");
  EXPECT_EQ(once, "x\\x0a\\x1b\\y\\xff");
  EXPECT_EQ(quote_input(once), once);
}

TEST(QuoteInput, InputErrorsAreOneLine) {
  const InputError e("dir/a\nb.obj", "objects[0].mesh", "bad \x1b[2J thing");
  EXPECT_STREQ(e.what(), "dir/a\\x0ab.obj: objects[0].mesh: bad \\x1b[2J thing");
}

}  // namespace
}  // namespace quote_test
}  // namespace pv
