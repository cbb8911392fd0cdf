#include "core/json.h"

#include <filesystem>

#include <gtest/gtest.h>

namespace coral::core {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("coral_json_test_" + name);
}

TEST(Json, RoundTripsAFile) {
  const auto path = temp_file("roundtrip.json");
  Json value = {{"a", 1}, {"b", {1.5, 2.5}}};
  write_json_file(path, value);
  EXPECT_EQ(read_json_file(path), value);
  std::filesystem::remove(path);
}

TEST(Json, MissingFileNamesTheFile) {
  try {
    read_json_file("/nonexistent/coral.json");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/coral.json"), std::string::npos);
  }
}

TEST(Json, CorruptFileNamesTheFile) {
  const auto path = temp_file("corrupt.json");
  write_text_file(path, "{\"a\": [1, 2");
  try {
    read_json_file(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
  }
  std::filesystem::remove(path);
}

TEST(Json, FieldErrorsNameTheField) {
  Json value = {{"size", "big"}};
  try {
    get_field<int>(value, "size", "config");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("config.size"), std::string::npos);
  }
  try {
    get_field<int>(value, "seed", "config");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("\"seed\""), std::string::npos);
  }
  EXPECT_EQ(get_field_or<int>(value, "seed", "config", 9), 9);
}

TEST(Json, AnIntegerFieldTakesOnlyAWholeNumberItCanHold) {
  // 6.7e63 as an int was undefined behaviour in the JSON library's conversion (policy_file_fuzz).
  const Json value = Json::parse(
      R"({"huge": 6.666e63, "half": 2.5, "whole": 3.0, "big": 4294967296, "minus": -1,
          "max": 2147483647, "min": -2147483648})");
  for (const char* key : {"huge", "half", "big"}) {
    try {
      get_field<int>(value, key, "config");
      FAIL() << key;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("config.") + key + " is "),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("not a whole number"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(get_field<int>(value, "whole", "config"), 3);
  EXPECT_EQ(get_field<int>(value, "max", "config"), 2147483647);
  EXPECT_EQ(get_field<int>(value, "min", "config"), -2147483648LL);
  EXPECT_EQ(get_field<long long>(value, "big", "config"), 4294967296LL);
  EXPECT_THROW(get_field<std::size_t>(value, "minus", "config"), Error);
  EXPECT_EQ(get_field<double>(value, "huge", "config"), 6.666e63);
}

TEST(Json, AnIntegerArraysElementsTakeOnlyWholeNumbersTheyCanHold) {
  // A tabular policy's actions [4.4e21, 11, 213] (policy_file_fuzz, after 9.9 M runs).
  const Json value =
      Json::parse(R"({"actions": [1, 4.4e21, 213], "fine": [1, 2.0, 3], "mixed": [1, "a"]})");
  try {
    get_field<std::vector<int>>(value, "actions", "policy");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("policy.actions[1] is 4.4e+21, not a whole number"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(get_field<std::vector<int>>(value, "fine", "policy"), (std::vector<int>{1, 2, 3}));
  EXPECT_THROW(get_field<std::vector<int>>(value, "mixed", "policy"), Error);
  EXPECT_EQ(get_field<std::vector<double>>(value, "actions", "policy")[1], 4.4e21);
}

}  // namespace
}  // namespace coral::core
