#pragma once
/// \file
/// FIPA DateTime (SC00070): `[+|-]YYYYMMDDThhmmssmmm[designator]`, absolute or (with a sign)
/// relative to now. JADE writes `Z` in place of `T` in its envelopes; both are accepted.

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace coral::acl {

/// A FIPA date and time, kept field by field so that it prints back exactly as it was read.
struct DateTime {
  /// '+' or '-' for a time relative to now, '\0' for an absolute time.
  char sign = '\0';
  int year = 0, month = 0, day = 0;
  int hour = 0, minute = 0, second = 0, millisecond = 0;
  /// Type designator letter after the time ('Z' = UTC), '\0' if none.
  char designator = '\0';

  /// Parses `text`; nullopt when it is not a FIPA DateTime (wrong length, digits, ranges).
  static std::optional<DateTime> parse(std::string_view text);
  /// The absolute UTC time `when` (millisecond precision), with designator 'Z'.
  static DateTime from_time_point(std::chrono::system_clock::time_point when);
  /// A relative time `+…` (or `-…` for a negative duration) of `duration`, counted in days,
  /// hours, minutes, seconds and milliseconds.
  static DateTime relative(std::chrono::milliseconds duration);

  /// True for `+…` / `-…` times.
  bool is_relative() const { return sign != '\0'; }
  /// For a relative time, its signed length (a year counts 365 days, a month 30).
  std::chrono::milliseconds duration() const;
  /// The instant this denotes; relative times are taken from `now`. Absolute times without a
  /// designator are read as UTC.
  std::chrono::system_clock::time_point to_time_point(
      std::chrono::system_clock::time_point now = std::chrono::system_clock::now()) const;
  /// The SC00070 text, always with 'T' between date and time.
  std::string to_string() const;

  bool operator==(const DateTime& other) const = default;
};

}  // namespace coral::acl
