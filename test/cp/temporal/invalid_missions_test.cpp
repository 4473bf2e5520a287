// SPDX-License-Identifier: BSD-3-Clause
// Every file in missions/invalid/ is a test: it must be rejected with the error its header
// comment announces (`<!-- expect-error: line N: message -->`), at that line, through the same
// path the CLI takes (read -> Mission::create -> Instance::create).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "cp/temporal/instance.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;

TEST_SUITE("cp/temporal") {
  TEST_CASE("invalid missions: each file fails with the announced message at the announced line") {
    const auto dir = test::kMissionsDir / "invalid";
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".xml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    REQUIRE(files.size() >= 25);
    LoadOptions options;
    options.catalog = orgmodel::Catalog::fromEnvironment();
    const std::regex header(R"(<!-- expect-error: line (\d+): (.*) -->)");
    for (const auto& file : files) {
      CAPTURE(file.filename().string());
      std::ifstream in(file);
      std::stringstream text;
      text << in.rdbuf();
      std::smatch match;
      const std::string content = text.str();
      REQUIRE(std::regex_search(content, match, header));
      const int line = std::stoi(match[1]);
      const std::string message = match[2];
      const auto result = loadInstance(file, options);
      CHECK_FALSE(result.instance);
      const auto& items = result.diagnostics.items();
      const bool found = std::any_of(items.begin(), items.end(), [&](const Diagnostic& d) {
        return d.severity == Severity::Error && d.pos.line == line && d.message.find(message) != std::string::npos &&
               d.pos.file == file.string();
      });
      INFO(result.diagnostics.format());
      CHECK_MESSAGE(found, "expected at line " << line << ": " << message);
      // one sentence, naming the entity: no newline inside a message
      for (const auto& d : items) CHECK(d.message.find('\n') == std::string::npos);
    }
  }
}
