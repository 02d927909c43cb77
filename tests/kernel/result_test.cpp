#include "coons/kernel/result.h"

#include <gtest/gtest.h>

namespace coons {
namespace {

Result<int> Half(int x) {
  if (x % 2)
    return MakeError(ErrorCode::kInvalidArgument, "odd value (got " + std::to_string(x) + ")");
  return x / 2;
}

Result<int> Quarter(int x) {
  COONS_ASSIGN_OR_RETURN(int h, Half(x));
  return Half(h);
}

TEST(Result, ValueAndErrorPropagation) {
  auto ok = Quarter(8);
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(*ok, 2);
  auto bad = Quarter(6);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message(), "odd value (got 3)");
}

TEST(Error, FormatsLocationAndNodePath) {
  Error e = MakeError(ErrorCode::kInvalidArgument, "sphere radius must be >= 0 (got -2.5)")
                .At(FileLoc{"part.scad", 14, 9})
                .WithParent("[1] sphere")
                .WithParent("difference");
  EXPECT_EQ(e.ToString(),
            "part.scad:14:9: sphere radius must be >= 0 (got -2.5) (node: difference/[1] sphere)");
  // The innermost location wins.
  Error moved = std::move(e).At(FileLoc{"other.scad", 1, 1});
  EXPECT_EQ(moved.loc()->file, "part.scad");
  EXPECT_EQ(std::string(ToString(ErrorCode::kParse)), "parse error");
}

TEST(Status, OkAndError) {
  Status s;
  EXPECT_TRUE(s.ok());
  Status e = MakeError(ErrorCode::kIo, "disk full");
  EXPECT_FALSE(e.ok());
  EXPECT_EQ(e.error().code(), ErrorCode::kIo);
}

}  // namespace
}  // namespace coons
