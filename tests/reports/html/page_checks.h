// What the report page tests share: the fixtures of tests/data/reports and text checks.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/build_paths.h"

namespace irl::reports::html::test {

inline nlohmann::json Fixture(const std::string& name) {
  std::ifstream in(std::string(irl::test_support::TestDataDir()) + "/reports/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}

inline bool Has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

inline int Count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

// Self-contained: no script, no external resource (the SVG namespace URI is not a fetch).
inline void ExpectSelfContained(const std::string& html) {
  EXPECT_FALSE(Has(html, "<script")) << "report pages need no script";
  EXPECT_FALSE(Has(html, "src=\"http"));
  EXPECT_FALSE(Has(html, "href=\"http"));
  EXPECT_FALSE(Has(html, "<link"));
  EXPECT_FALSE(Has(html, "@import"));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_TRUE(Has(html, "</html>"));
}

}  // namespace irl::reports::html::test
