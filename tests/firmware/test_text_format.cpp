#include <limits>

#include "firmware/text_format.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(TextBuffer) {
  char storage[32];
  fw::TextBuffer b{storage, sizeof storage};
};

TEST(TextBuffer, FormatsIntegersAndFixedPoint) {
  b.uint(0).text(" ").uint(18446744073709551615ull).text(" ").int64(-42);
  STRCMP_EQUAL("0 18446744073709551615 -42", b.c_str());
  b.clear();
  b.fixed(3.14159, 3).text(" ").fixed(-0.0005, 3).text(" ").fixed(2.0, 0).text(" ").fixed(0.999, 2);
  STRCMP_EQUAL("3.142 -0.001 2 1.00", b.c_str());
}

TEST(TextBuffer, PrintsNonFiniteAsWords) {
  b.fixed(std::numeric_limits<double>::quiet_NaN(), 2).text(" ").fixed(-std::numeric_limits<double>::infinity(), 2);
  STRCMP_EQUAL("nan -inf", b.c_str());
}

TEST(TextBuffer, TruncatesWithoutOverflow) {
  char small[6];
  fw::TextBuffer t(small, sizeof small);
  t.text("abcdefghij");
  STRCMP_EQUAL("abcde", t.c_str());
  LONGS_EQUAL(5, t.size());
}

TEST(TextBuffer, PadsFields) {
  b.padded("ab", 5).text("|");
  STRCMP_EQUAL("ab   |", b.c_str());
}
