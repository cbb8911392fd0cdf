#include "apps/registry.h"

#include <gtest/gtest.h>

namespace coral::apps {
namespace {

int one() { return 1; }
int two() { return 2; }

const Registry<int (*)()> table("number", {{"one", "the first", &one}, {"two", "", &two}});

TEST(Registry, FindsByName) {
  EXPECT_EQ(table.at("one")(), 1);
  EXPECT_EQ(table.at("two")(), 2);
  EXPECT_EQ(table.entry("one").description, "the first");
  EXPECT_EQ(table.names(), (std::vector<std::string>{"one", "two"}));
  EXPECT_EQ(table.names_text(), "one or two");
  EXPECT_EQ(table.described_text(), "one (the first) or two");
}

TEST(Registry, AnUnknownNameListsTheValidOnes) {
  try {
    table.at("three");
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_STREQ(e.what(), "unknown number \"three\" (one or two)");
  }
}

TEST(Registry, TheCommandLineTakesItsNames) {
  CLI::App app;
  std::string name;
  app.add_option("--number", name)->check(table.check());
  EXPECT_NO_THROW(app.parse("--number two", false));
  EXPECT_EQ(name, "two");
  try {
    app.parse("--number three", false);
    FAIL() << "no error";
  } catch (const CLI::ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown number \"three\" (one or two)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace coral::apps
