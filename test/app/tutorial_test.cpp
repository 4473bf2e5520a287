// SPDX-License-Identifier: BSD-3-Clause
// docs/tutorial.md (and the complete examples of mission-format.md and orgmodel-toml.md) is
// executable: every file it shows in a block ```xml file=NAME (or toml) is
// written to a fresh directory, and every line of every ```sh block is run there in order, with
// the built `redplan` first on PATH. A line ending in `# exit N` must exit with N, every other
// line with 0. So the tutorial cannot drift from what the program does.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

/// Runs the document's files and commands; returns {files written, commands run}.
std::pair<int, int> runDocument(const std::string& page) {
    std::ifstream in(redplan::test::kSourceDir / "docs" / page);
    REQUIRE(in);
    const fs::path dir = fs::temp_directory_path() / ("redplan_doc_" + std::to_string(getpid()) + "_" + page);
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string path = redplan::test::kRedplanExe.parent_path().string();
    const std::regex fileFence(R"(^```(xml|toml) file=(\S+)\s*$)");
    const std::regex exitNote(R"(#\s*exit\s+(\d+)\s*$)");
    std::string line, block, fileName;
    enum { Text, File, Shell } state = Text;
    int commands = 0, files = 0;
    while (std::getline(in, line)) {
      std::smatch m;
      if (state == Text) {
        if (std::regex_match(line, m, fileFence)) {
          state = File;
          fileName = m[2];
          block.clear();
        } else if (line == "```sh") {
          state = Shell;
        }
        continue;
      }
      if (line == "```") {
        if (state == File) {
          std::ofstream(dir / fileName) << block;
          ++files;
        }
        state = Text;
        continue;
      }
      if (state == File) {
        block += line + "\n";
        continue;
      }
      if (line.empty() || line[0] == '#') continue;
      int expected = 0;
      if (std::regex_search(line, m, exitNote)) expected = std::stoi(m[1]);
      CAPTURE(line);
      const std::string cmd = "cd '" + dir.string() + "' && PATH='" + path + "':\"$PATH\" sh -c '" +
                              std::regex_replace(line, std::regex("'"), "'\\''") + "' >>log.txt 2>&1";
      const int status = std::system(cmd.c_str());
      CHECK(WIFEXITED(status));
      CHECK(WEXITSTATUS(status) == expected);
      ++commands;
    }
    fs::remove_all(dir);
    return {files, commands};
}

}  // namespace

TEST_SUITE("app") {
  TEST_CASE("tutorial: every command of docs/tutorial.md runs with the exit code it shows") {
    const auto [files, commands] = runDocument("tutorial.md");
    CHECK(files >= 1);
    CHECK(commands >= 5);
  }

  TEST_CASE("documentation: the complete examples of mission-format.md and orgmodel-toml.md load") {
    for (const char* page : {"mission-format.md", "orgmodel-toml.md"}) {
      CAPTURE(page);
      const auto [files, commands] = runDocument(page);
      CHECK(files >= 1);
      CHECK(commands >= 1);
    }
  }
}
