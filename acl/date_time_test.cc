#include "acl/date_time.h"

#include <gtest/gtest.h>

namespace coral::acl {
namespace {

using namespace std::chrono;

TEST(DateTime, ParsesAbsoluteTimesWithTOrZ) {
  auto t = DateTime::parse("20261212T123501308");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->year, 2026);
  EXPECT_EQ(t->month, 12);
  EXPECT_EQ(t->second, 1);
  EXPECT_EQ(t->designator, '\0');
  auto z = DateTime::parse("20261212Z123501308");
  ASSERT_TRUE(z);
  EXPECT_EQ(z->to_string(), "20261212T123501308");
  auto utc = DateTime::parse("20000229T000000000Z");
  ASSERT_TRUE(utc);
  EXPECT_EQ(utc->designator, 'Z');
  EXPECT_EQ(utc->to_string(), "20000229T000000000Z");
}

TEST(DateTime, RejectsMalformedDates) {
  for (const char* bad :
       {"", "2026", "20261212X123501308", "20261232T000000000", "20230229T000000000",
        "20261212T240000000", "2026121aT000000000", "20261212T1235013089Z", "+0000000T000000000"}) {
    EXPECT_FALSE(DateTime::parse(bad)) << bad;
  }
}

TEST(DateTime, RelativeTimesCountFromNow) {
  auto t = DateTime::parse("+00000000T000130250");
  ASSERT_TRUE(t);
  EXPECT_TRUE(t->is_relative());
  EXPECT_EQ(t->duration(), milliseconds(90250));
  auto now = system_clock::now();
  EXPECT_EQ(t->to_time_point(now), now + milliseconds(90250));
  EXPECT_EQ(DateTime::relative(milliseconds(90250)), *t);
  EXPECT_EQ(DateTime::relative(milliseconds(-5)).to_string(), "-00000000T000000005");
  EXPECT_EQ(DateTime::relative(hours(24 * 400)).duration(), hours(24 * 400));
}

TEST(DateTime, AbsoluteTimesConvertBothWays) {
  sys_days day = 2026y / December / 12;
  auto when = day + hours(12) + minutes(35) + seconds(1) + milliseconds(308);
  DateTime t = DateTime::from_time_point(when);
  EXPECT_EQ(t.to_string(), "20261212T123501308Z");
  EXPECT_EQ(t.to_time_point(), when);
}

}  // namespace
}  // namespace coral::acl
