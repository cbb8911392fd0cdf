#include "acl/date_time.h"

#include <cstdio>

namespace coral::acl {
namespace {

bool read_digits(std::string_view text, size_t at, size_t count, int& out) {
  int value = 0;
  for (size_t i = at; i < at + count; ++i) {
    char c = text[i];
    if (c < '0' || c > '9') return false;
    value = value * 10 + (c - '0');
  }
  out = value;
  return true;
}

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

}  // namespace

std::optional<DateTime> DateTime::parse(std::string_view text) {
  DateTime result;
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) {
    result.sign = text[0];
    text.remove_prefix(1);
  }
  if (text.size() == 19) {
    if (!is_letter(text[18])) return std::nullopt;
    result.designator = text[18];
    text.remove_suffix(1);
  }
  if (text.size() != 18) return std::nullopt;
  char separator = text[8];
  if (separator != 'T' && separator != 't' && separator != 'Z' && separator != 'z') {
    return std::nullopt;
  }
  if (!read_digits(text, 0, 4, result.year) || !read_digits(text, 4, 2, result.month) ||
      !read_digits(text, 6, 2, result.day) || !read_digits(text, 9, 2, result.hour) ||
      !read_digits(text, 11, 2, result.minute) || !read_digits(text, 13, 2, result.second) ||
      !read_digits(text, 15, 3, result.millisecond)) {
    return std::nullopt;
  }
  if (result.hour > 23 || result.minute > 59 || result.second > 59) return std::nullopt;
  if (!result.is_relative()) {
    using namespace std::chrono;
    year_month_day date{std::chrono::year(result.year), std::chrono::month(result.month),
                        std::chrono::day(result.day)};
    if (!date.ok()) return std::nullopt;
  }
  return result;
}

DateTime DateTime::from_time_point(std::chrono::system_clock::time_point when) {
  using namespace std::chrono;
  auto ms = time_point_cast<milliseconds>(when);
  auto days = floor<std::chrono::days>(ms);
  year_month_day date{days};
  hh_mm_ss<milliseconds> time{ms - days};
  DateTime result;
  result.year = static_cast<int>(date.year());
  result.month = static_cast<int>(static_cast<unsigned>(date.month()));
  result.day = static_cast<int>(static_cast<unsigned>(date.day()));
  result.hour = static_cast<int>(time.hours().count());
  result.minute = static_cast<int>(time.minutes().count());
  result.second = static_cast<int>(time.seconds().count());
  result.millisecond = static_cast<int>(time.subseconds().count());
  result.designator = 'Z';
  return result;
}

DateTime DateTime::relative(std::chrono::milliseconds duration) {
  DateTime result;
  result.sign = duration.count() < 0 ? '-' : '+';
  long long ms = duration.count() < 0 ? -duration.count() : duration.count();
  result.millisecond = static_cast<int>(ms % 1000);
  ms /= 1000;
  result.second = static_cast<int>(ms % 60);
  ms /= 60;
  result.minute = static_cast<int>(ms % 60);
  ms /= 60;
  result.hour = static_cast<int>(ms % 24);
  ms /= 24;
  result.year = static_cast<int>(ms / 365);
  result.day = static_cast<int>(ms % 365);
  // Days beyond 99 do not fit the two-digit day field: carry them into months of 30 days.
  result.month = result.day / 30;
  result.day %= 30;
  return result;
}

std::chrono::milliseconds DateTime::duration() const {
  long long days = 365LL * year + 30LL * month + day;
  long long ms = ((((days * 24 + hour) * 60 + minute) * 60) + second) * 1000LL + millisecond;
  return std::chrono::milliseconds(sign == '-' ? -ms : ms);
}

std::chrono::system_clock::time_point DateTime::to_time_point(
    std::chrono::system_clock::time_point now) const {
  using namespace std::chrono;
  if (is_relative()) return now + duration();
  sys_days date{std::chrono::year(year) / std::chrono::month(month) / std::chrono::day(day)};
  return date + hours(hour) + minutes(minute) + seconds(second) + milliseconds(millisecond);
}

std::string DateTime::to_string() const {
  char buffer[32];
  int n = std::snprintf(buffer, sizeof buffer, "%s%04d%02d%02dT%02d%02d%02d%03d",
                        sign ? (sign == '-' ? "-" : "+") : "", year, month, day, hour, minute,
                        second, millisecond);
  std::string text(buffer, static_cast<size_t>(n));
  if (designator) text.push_back(designator);
  return text;
}

}  // namespace coral::acl
