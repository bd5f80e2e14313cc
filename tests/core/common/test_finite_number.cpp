#include "common/finite_number.h"

#include <gtest/gtest.h>

namespace intent {
namespace {

TEST(FiniteNumber, TakesAWholeFiniteNumberAndNothingElse) {
  EXPECT_EQ(toFiniteNumber("1.5"), 1.5);
  EXPECT_EQ(toFiniteNumber(" -2 "), -2.0);
  EXPECT_EQ(toFiniteNumber("+3"), 3.0);
  for (const char* bad : {"", " ", "1.5m", "nan", "inf", "+", "1 2", "0x10"}) EXPECT_FALSE(toFiniteNumber(bad)) << bad;
}

}  // namespace
}  // namespace intent
