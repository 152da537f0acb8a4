#include "ethoarena/common/error.hpp"

#include <gtest/gtest.h>

namespace ethoarena {
namespace {

TEST(ErrorTest, MessageNamesPlaceAndCategory) {
  const Error e(ErrorCategory::kParse, SourceLocation{"a.fll", 12, 5}, "expected 'is'");
  EXPECT_STREQ(e.what(), "a.fll:12:5: parse error: expected 'is'");
  EXPECT_EQ(e.category(), ErrorCategory::kParse);
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->line, 12);
  EXPECT_EQ(e.detail(), "expected 'is'");
}

TEST(ErrorTest, LocationWithoutColumnOrLine) {
  EXPECT_EQ((SourceLocation{"f", 3, 0}.str()), "f:3");
  EXPECT_EQ((SourceLocation{"f", 0, 0}.str()), "f");
}

TEST(ErrorTest, MessageWithoutPlace) {
  const Error e(ErrorCategory::kValidation, "profile value 1.5 outside [0, 1]");
  EXPECT_STREQ(e.what(), "validation error: profile value 1.5 outside [0, 1]");
  EXPECT_FALSE(e.where().has_value());
}

TEST(ErrorTest, ExitCodesPerCategory) {
  EXPECT_EQ(exit_code_for(ErrorCategory::kParse), exit_code::kDataErr);
  EXPECT_EQ(exit_code_for(ErrorCategory::kIo), exit_code::kIoErr);
  EXPECT_EQ(exit_code_for(ErrorCategory::kUsage), exit_code::kUsage);
  EXPECT_EQ(exit_code_for(ErrorCategory::kMiddleware), exit_code::kSoftware);
}

}  // namespace
}  // namespace ethoarena
