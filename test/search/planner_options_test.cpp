// SPDX-License-Identifier: BSD-3-Clause
// The option table: defaults come from the tree, printOptions round-trips through the TOML
// reader, range and type errors are positioned diagnostics, TemPl configuration XML maps the
// keys with a meaning and warns about the rest.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>
#include <set>

#include "search/planner_options.hpp"
#include "test/corpus.hpp"
#include "test_paths.hpp"

namespace {

using namespace redplan::search;
namespace fs = std::filesystem;

fs::path writeTemp(const std::string& name, const std::string& text) {
  fs::path p = fs::temp_directory_path() / ("redplan_search_test_" + name);
  std::ofstream(p) << text;
  return p;
}

bool hasMessage(const redplan::Diagnostics& d, const std::string& part, int line = -1) {
  for (const auto& x : d.items())
    if (x.message.find(part) != std::string::npos && (line < 0 || x.pos.line == line)) return true;
  return false;
}

}  // namespace

TEST_SUITE("search") {
TEST_CASE("planner options: names are unique and every default is within its range") {
  std::set<std::string> names;
  PlannerOptions defaults;
  for (const auto& s : optionTable()) {
    CHECK(names.insert(s.name).second);
    if (!s.alias.empty() && s.alias != s.name) CHECK(names.insert(s.alias).second);
    CHECK(!s.help.empty());
  }
  redplan::Diagnostics d;
  checkOptions(defaults, d);
  CHECK_FALSE(d.hasErrors());
}

TEST_CASE("planner options: printOptions round-trips through the TOML reader") {
  PlannerOptions o;
  o.search.strategy = Strategy::RbsGeometric;
  o.search.timeLimitSeconds = 12.5;
  o.search.threads = 2;
  o.model.psiMobile = 2;
  o.model.semantics.beta = -50;
  o.model.semantics.eMaxKwh = 3.25;
  o.model.semantics.allowPartial = true;
  o.output.planFile = "out/plan.json";
  o.seed = 77;
  fs::path p = writeTemp("roundtrip.toml", printOptions(o));
  PlannerOptions back;
  redplan::Diagnostics d;
  loadConfigFile(p, back, d);
  INFO(d.format());
  CHECK_FALSE(d.hasErrors());
  CHECK(printOptions(back) == printOptions(o));
  CHECK((back.search.strategy == Strategy::RbsGeometric));
  CHECK(back.model.semantics.eMaxKwh.value_or(0) == 3.25);
  CHECK(back.seed == 77);
  // and "auto" clears E_max again
  PlannerOptions dflt;
  fs::path q = writeTemp("default.toml", printOptions(dflt));
  loadConfigFile(q, back, d);
  CHECK_FALSE(back.model.semantics.eMaxKwh.has_value());
}

TEST_CASE("planner options: TOML errors carry the line and name the option") {
  fs::path p = writeTemp("bad.toml",
                         "[search]\nthreads = 0\nstrategy = \"fast\"\nbogus = 1\n[model]\npsi-mobile = \"two\"\n");
  PlannerOptions o;
  redplan::Diagnostics d;
  loadTomlConfig(p, o, d);
  CHECK(hasMessage(d, "option search.strategy: expected one of", 3));
  CHECK(hasMessage(d, "unknown option 'search.bogus'", 4));
  CHECK(hasMessage(d, "model.psi-mobile", 6));
  checkOptions(o, d, p.string());
  CHECK(hasMessage(d, "search.threads = 0 is outside"));
  redplan::Diagnostics syntax;
  loadTomlConfig(writeTemp("syntax.toml", "[search\nthreads = 2\n"), o, syntax);
  REQUIRE(syntax.hasErrors());
  CHECK(syntax.items().front().pos.line == 1);
}

TEST_CASE("planner options: every choice name sets a distinct value that prints back as that name") {
  // The names come from one {enumerator, name} table per enum; a name that set the wrong
  // enumerator, or two names for one value, would print back differently.
  for (const auto& s : optionTable()) {
    if (s.kind != OptionKind::Choice) continue;
    INFO(s.name);
    REQUIRE(!s.choices.empty());
    std::set<std::string> printed;
    for (const auto& name : s.choices) {
      PlannerOptions o;
      CHECK(s.set(o, name).empty());
      CHECK(s.get(o) == name);
      printed.insert(s.get(o));
    }
    CHECK(printed.size() == s.choices.size());
    PlannerOptions o;
    CHECK_FALSE(s.set(o, "no-such-choice").empty());
  }
}

TEST_CASE("planner options: the flow options set the model's flow options, their one home") {
  PlannerOptions o;
  redplan::Diagnostics d;
  CHECK(applyOption(o, "flow.integral", "false", {}, d));
  CHECK(applyOption(o, "flow.lp-iteration-limit", "77", {}, d));
  CHECK_FALSE(o.model.flow.integral);
  CHECK(o.model.flow.limits.iterationLimit == 77);
  CHECK(toString(Strategy::RbsGeometric) == "rbs-geometric");
  CHECK((parseStrategy("rbs-luby") == Strategy::RbsLuby));
  CHECK_FALSE(parseStrategy("visits").has_value());
}

TEST_CASE("planner options: command-line style values by name or alias") {
  PlannerOptions o;
  redplan::Diagnostics d;
  CHECK(applyOption(o, "time-limit", "5", {}, d));
  CHECK(applyOption(o, "search.strategy", "lns", {}, d));
  CHECK(applyOption(o, "psi-immobile", "1", {}, d));
  CHECK(applyOption(o, "energy-max", "auto", {}, d));
  CHECK(o.search.timeLimitSeconds == 5.0);
  CHECK((o.search.strategy == Strategy::Lns));
  CHECK(o.model.psiImmobile == 1);
  CHECK_FALSE(applyOption(o, "threads", "two", {}, d));
  CHECK_FALSE(applyOption(o, "no-such-option", "1", {}, d));
  CHECK(d.errorCount() == 2);
}

TEST_CASE("planner options: an upstream TemPl configuration maps meaningful keys, warns about the rest") {
  const std::string xml = R"(<?xml version="1.0"?>
<templ-configuration><TransportNetwork>
  <logging><basedir>/tmp</basedir></logging>
  <search><options>
    <cutoff>2</cutoff><nogoods_limit>64</nogoods_limit><threads>2</threads>
    <epoch_timeout_in_s>60</epoch_timeout_in_s><total_timeout_in_s>900</total_timeout_in_s>
    <role-usage>
      <mobile><bounded>true</bounded><bound-offset>2</bound-offset></mobile>
      <immobile><bounded>false</bounded><bound-offset>3</bound-offset></immobile>
    </role-usage>
  </options></search>
</TransportNetwork></templ-configuration>
)";
  PlannerOptions o;
  redplan::Diagnostics d;
  loadConfigFile(writeTemp("templ.xml", xml), o, d);
  INFO(d.format());
  CHECK_FALSE(d.hasErrors());
  CHECK(o.search.restartScale == 2);
  CHECK(o.search.nogoodsLimit == 64);
  CHECK(o.search.threads == 2);
  CHECK(o.search.timeLimitSeconds == 900.0);
  CHECK(o.model.psiMobile == 2);
  CHECK(o.model.psiImmobile == 0);  // bounded = false: equality, no redundancy
  CHECK(hasMessage(d, "'logging/basedir' has no meaning", 3));
  CHECK(hasMessage(d, "epoch_timeout_in_s' ignored"));
  redplan::Diagnostics bad;
  loadConfigFile(writeTemp("templ_bad.xml", "<templ-configuration><TransportNetwork><search><options>"
                                            "<threads>many</threads></options></search></TransportNetwork></templ-configuration>"),
                 o, bad);
  CHECK(hasMessage(bad, "search.threads"));
}

TEST_CASE("planner options: the shipped upstream configurations load without errors") {
  REDPLAN_SKIP_WITHOUT_CORPUS();
  int loaded = 0;
  for (const auto& e : fs::directory_iterator(redplan::test::kCorpusDir / "templ/test/data/configuration")) {
    std::ifstream in(e.path());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("<TransportNetwork>") == std::string::npos) continue;  // generator/test configs
    PlannerOptions o;
    redplan::Diagnostics d;
    loadTemplConfig(e.path(), o, d);
    INFO(e.path().string(), "\n", d.format());
    CHECK_FALSE(d.hasErrors());
    ++loaded;
  }
  CHECK(loaded >= 1);
}

TEST_CASE("planner options: derived seeds differ per stream and repeat per seed") {
  CHECK(deriveSeed(1, 0) == deriveSeed(1, 0));
  CHECK(deriveSeed(1, 0) != deriveSeed(1, 1));
  CHECK(deriveSeed(1, 0) != deriveSeed(2, 0));
}
}

namespace {

/// The printed default of an option as docs/options.md shows it (TOML literal).
std::string documentedDefault(const OptionSpec& s) {
  const std::string v = s.get(PlannerOptions{});
  switch (s.kind) {
    case OptionKind::Choice:
    case OptionKind::Text: return "\"" + v + "\"";
    case OptionKind::OptionalReal: return v.empty() ? "\"auto\"" : v;
    default: return v;
  }
}

/// Cells of a markdown table row ("| a | b |" -> {"a", "b"}), trimmed. No cell holds a '|'.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = line.find('|') + 1;
  for (std::size_t bar; (bar = line.find('|', start)) != std::string::npos; start = bar + 1) {
    std::string c = line.substr(start, bar - start);
    const auto first = c.find_first_not_of(' ');
    c = first == std::string::npos ? std::string() : c.substr(first, c.find_last_not_of(' ') - first + 1);
    out.push_back(c);
  }
  return out;
}

std::string unquote(std::string s) {
  if (s.size() >= 2 && s.front() == '`' && s.back() == '`') return s.substr(1, s.size() - 2);
  return s;
}

}  // namespace

TEST_CASE("planner options: docs/options.md lists every option with the table's default, alias and help") {
  std::ifstream in(redplan::test::kSourceDir / "docs" / "options.md");
  REQUIRE(in);
  std::map<std::string, std::vector<std::string>> rows;  // option name -> its cells
  for (std::string line; std::getline(in, line);)
    if (line.rfind("| `", 0) == 0) {
      auto c = cells(line);
      REQUIRE(c.size() == 5);
      rows[unquote(c[0])] = c;
    }
  std::set<std::string> names;
  for (const auto& s : optionTable()) {
    INFO("option ", s.name);
    names.insert(s.name);
    const auto it = rows.find(s.name);
    REQUIRE(it != rows.end());
    const auto& c = it->second;
    CHECK(c[1] == (s.alias.empty() ? std::string() : "--" + s.alias));
    CHECK(unquote(c[2]) == documentedDefault(s));
    CHECK(c[3] == s.help);
    // The TemPl key may be followed by a remark in parentheses.
    if (s.templKey.empty())
      CHECK(c[4].empty());
    else
      CHECK(c[4].rfind(s.templKey, 0) == 0);
  }
  for (const auto& [name, c] : rows) {
    INFO("documented option ", name);
    CHECK(names.count(name) == 1);  // no row for an option that does not exist
  }
}
