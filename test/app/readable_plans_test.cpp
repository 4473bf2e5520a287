// SPDX-License-Identifier: BSD-3-Clause
// Issue 17 item 3 (readable plans): what `redplan analyse` and the `redplan solve` summary say
// about a plan, checked against the plan file itself. Mission time (h:mm:ss, days when needed) is
// computed here independently of cp/plan/mission_time.cpp. One test case per bullet, named after it.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "test/redplan_process.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using redplan::test::quoted;
using redplan::test::readFile;
using redplan::test::runRedplan;

namespace {

/// h:mm:ss, or "Nd hh:mm:ss" from one day on.
std::string hms(double seconds) {
  long long s = std::llround(seconds);
  const long long d = s / 86400;
  s %= 86400;
  char buf[64];
  if (d > 0)
    std::snprintf(buf, sizeof buf, "%lldd %02lld:%02lld:%02lld", d, s / 3600, (s % 3600) / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, (s % 3600) / 60, s % 60);
  return buf;
}

/// The lines of `text` from the one equal to `heading` to the next empty line.
std::vector<std::string> section(const std::string& text, const std::string& heading) {
  std::istringstream in(text);
  std::vector<std::string> out;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line == heading) {
      inside = true;
      continue;
    }
    if (inside && line.empty()) break;
    if (inside) out.push_back(line);
  }
  return out;
}

/// two-rovers-image with a 600 s minimum on both image requirements and a return to the depot that
/// nothing asks to last: requirements 1 and 2 last >= 600 s, requirement 3 the minimum (1 s).
fs::path writeMission() {
  std::string xml = readFile(redplan::test::kMissionsDir / "tiny" / "two-rovers-image.xml");
  const std::string schema = "http://www.rock-robotics.org/2014/01/om-schema#";
  xml.insert(xml.find("  </requirements>"),
             "    <requirement id=\"3\">\n      <spatial-requirement><location><id>depot</id></location>"
             "</spatial-requirement>\n      <temporal-requirement><from>t4</from><to>t5</to></temporal-requirement>\n"
             "      <resource-requirement><resource><model>" + schema +
                 "SherpaTT</model><minCardinality>1</minCardinality></resource></resource-requirement>\n"
                 "    </requirement>\n");
  xml.insert(xml.find("    </temporal-constraints>"),
             "      <lessThan lval=\"t3\" rval=\"t4\"/>\n"
             "      <duration min=\"600\"><from>t2</from><to>t3</to></duration>\n");
  const fs::path p = redplan::test::tempPath("readable.xml");
  std::ofstream(p) << xml;
  return p;
}

/// The mission solved once for every test case here (about a second).
struct Solved {
  fs::path mission, plan;
  std::string summary;
  json j;
};

const Solved& solved() {
  static const Solved s = [] {
    Solved r;
    r.mission = writeMission();
    r.plan = redplan::test::tempPath("readable.plan.json");
    auto run = runRedplan("solve " + quoted(r.mission) + " --time-limit 30 --out " + quoted(r.plan));
    INFO(run.err);
    REQUIRE((run.code == 0 || run.code == 8));  // a plan (optimal, or optimal under the restriction)
    r.summary = run.out;
    r.j = json::parse(readFile(r.plan));
    return r;
  }();
  return s;
}

std::map<std::string, double> timesOf(const json& plan) {
  std::map<std::string, double> t;
  for (const auto& x : plan["times"]) t[x["timepoint"].get<std::string>()] = x["time"].get<double>();
  return t;
}

std::string interval(double from, const json& to) {
  if (to.is_null()) return fmt::format("[{}, end] ({} .. end)", from, hms(from));
  return fmt::format("[{}, {}] ({} .. {})", from, to.get<double>(), hms(from), hms(to.get<double>()));
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_SUITE("app") {
TEST_CASE("readable plans: mission time helper of this test reads days, hours, minutes and seconds") {
  CHECK(hms(0) == "0:00:00");
  CHECK(hms(5101) == "1:25:01");
  CHECK(hms(231700) == "2d 16:21:40");
}

TEST_CASE("readable plans: times shown as mission time (d h:m:s) beside seconds in the routes and legs of the summary and analyse") {
  const auto& s = solved();
  const auto text = runRedplan("analyse " + quoted(s.mission) + " " + quoted(s.plan));
  REQUIRE(text.code == 0);
  const auto md = runRedplan("analyse " + quoted(s.mission) + " " + quoted(s.plan) + " --format markdown");
  REQUIRE(md.code == 0);
  REQUIRE(!s.j["legs"].empty());
  for (const auto& l : s.j["legs"]) {
    const std::string span = fmt::format("{} -> {} {}", l["from"].get<std::string>(), l["to"].get<std::string>(),
                                         interval(l["departure"].get<double>(), l["arrival"]));
    CHECK_MESSAGE(contains(s.summary, span), span);
    CHECK_MESSAGE(contains(text.out, span), span);
    const std::string dep = fmt::format("| {} s ({}) |", l["departure"].get<double>(), hms(l["departure"].get<double>()));
    CHECK_MESSAGE(contains(md.out, dep), dep);
  }
  for (const auto& a : s.j["agents"]) {
    std::string route;
    for (const auto& st : a["route"])
      route += (route.empty() ? "" : " -> ") + st["location"].get<std::string>() + " " +
               interval(st["arrival"].get<double>(), st["departure"]);
    const std::string line = "  " + a["agent"].get<std::string>() + ": " + route;
    CHECK_MESSAGE(contains(s.summary, line + "\n"), line);
    CHECK_MESSAGE(contains(text.out, line + "; E "), line);
  }
  // Reconfigurations: when and how long, both in mission time.
  for (const auto& line : section(text.out, "Reconfigurations")) {
    if (line == "  none") continue;
    CHECK(std::regex_search(line, std::regex(R"(before [0-9.]+ s \([0-9]+:[0-9]{2}:[0-9]{2}\):.* rho [0-9.]+ s \([0-9]+:[0-9]{2}:[0-9]{2}\)$)")));
  }
}

TEST_CASE("readable plans: analyse shows each timepoint's time, by time") {
  const auto& s = solved();
  const auto r = runRedplan("analyse " + quoted(s.mission) + " " + quoted(s.plan));
  REQUIRE(r.code == 0);
  const auto lines = section(r.out, "Timepoints (by time)");
  const auto times = timesOf(s.j);
  REQUIRE(lines.size() == times.size());
  double previous = -1;
  for (const auto& line : lines) {
    std::istringstream in(line);
    std::string name;
    in >> name;
    REQUIRE(times.count(name) == 1);
    const double t = times.at(name);
    CHECK(t >= previous);
    previous = t;
    CHECK_MESSAGE(contains(line, fmt::format("{} s ({})", t, hms(t))), line);
  }
}

TEST_CASE("readable plans: analyse shows each requirement's duration and what it asked for") {
  const auto& s = solved();
  const auto r = runRedplan("analyse " + quoted(s.mission) + " " + quoted(s.plan));
  REQUIRE(r.code == 0);
  const auto times = timesOf(s.j);
  const std::string out = r.out;
  for (const auto& q : s.j["requirements"]) {
    const int id = q["id"].get<int>();
    const auto head = out.find(fmt::format("  requirement {} at {} [", id, q["location"].get<std::string>()));
    REQUIRE(head != std::string::npos);
    const std::string block = out.substr(head, out.find("\n  requirement", head + 1) - head);
    const double d = times.at(q["to"].get<std::string>()) - times.at(q["from"].get<std::string>());
    CHECK_MESSAGE(contains(block, fmt::format("lasts {} s ({})", d, hms(d))), block);
    if (id == 1 || id == 2) CHECK(d >= 600);  // the duration constraint
    // What the mission asked for, in the mission's own terms.
    if (id == 0) CHECK(contains(block, "asks for SherpaTT >= 1, CoyoteIII >= 1"));
    if (id == 1 || id == 2) CHECK(contains(block, "asks for LocationImageProvider"));
    if (id == 3) CHECK(contains(block, "asks for SherpaTT >= 1"));
    for (const auto& a : q["agents"]) CHECK(contains(block, a.get<std::string>()));
  }
}

TEST_CASE("readable plans: analyse marks the requirement that sets SAF") {
  const auto& s = solved();
  const auto r = runRedplan("analyse " + quoted(s.mission) + " " + quoted(s.plan));
  REQUIRE(r.code == 0);
  // The lowest reliability among the requirements that are not start requirements (r0 is one).
  int lowest = -1;
  double low = 2;
  for (const auto& q : s.j["requirements"]) {
    if (q["id"].get<int>() == 0) continue;
    if (q["reliability"].get<double>() < low) {
      low = q["reliability"].get<double>();
      lowest = q["id"].get<int>();
    }
  }
  CHECK(std::abs(low - s.j["cost"]["saf"].get<double>()) < 1e-9);
  std::size_t marks = 0;
  for (auto at = r.out.find("(sets SAF)"); at != std::string::npos; at = r.out.find("(sets SAF)", at + 1)) ++marks;
  CHECK(marks == 1);
  const auto line = r.out.substr(r.out.rfind('\n', r.out.find("(sets SAF)")) + 1);
  CHECK_MESSAGE(line.rfind(fmt::format("  requirement {} at ", lowest), 0) == 0, line.substr(0, 60));
  CHECK(contains(r.out, "  requirement 0 at depot [t0,t1] (start requirement)\n"));
}

TEST_CASE("readable plans: analyse notes requirements that last the minimum because no duration is asked for") {
  const auto& s = solved();
  const auto r = runRedplan("analyse " + quoted(s.mission) + " " + quoted(s.plan));
  REQUIRE(r.code == 0);
  const auto at = r.out.find("note: requirement");
  REQUIRE(at != std::string::npos);
  const std::string note = r.out.substr(at, r.out.find('\n', at) - at);
  // Requirement 3 lasts 1 s because nothing asks for longer; 1 and 2 have their 600 s constraint,
  // and the start requirement 0 is not a task.
  CHECK_MESSAGE(contains(note, "note: requirement 3 lasts 1 s, the least allowed"), note);
  CHECK(contains(note, "--min-activity SECONDS"));
  CHECK(contains(note, "duration constraint"));
  // A plan made with a minimum activity has the minimum in its note, and the note names the option.
  const fs::path plan = redplan::test::tempPath("readable-min.plan.json");
  auto m = runRedplan("solve " + quoted(s.mission) + " --min-activity 900 --time-limit 30 --out " + quoted(plan));
  REQUIRE((m.code == 0 || m.code == 8));
  auto a = runRedplan("analyse " + quoted(s.mission) + " " + quoted(plan) + " --min-activity 900");
  REQUIRE(a.code == 0);
  // The image requirements last 900 s too, but they ask for a duration themselves: not in the note.
  CHECK_MESSAGE(contains(a.out, "note: requirement 3 lasts 900 s, the least allowed"), a.out);
  CHECK(contains(a.out, "asks for LocationImageProvider; lasts 900 s (0:15:00)"));
  fs::remove(plan);
}

TEST_CASE("readable plans: the summary explains SAT, SAF, E and E_max in words and names no source file") {
  const auto& s = solved();
  const std::string& out = s.summary;
  CHECK(contains(out, "SAT: share of requirements met"));
  CHECK(contains(out, "SAF: lowest probability that a requirement's agents keep working until its end"));
  CHECK(contains(out, "E: energy of the agents taking part"));
  CHECK(contains(out, "E_max: the reference energy E is divided by"));
  CHECK(std::regex_search(out, std::regex(R"(E_max: [0-9.]+ kWh \(derived from the mission)")));
  // Pointers go to user documentation that exists in the repository, never to code.
  CHECK_FALSE(std::regex_search(out, std::regex(R"([A-Za-z0-9_/]+\.(hpp|cpp|h|cc)\b)")));
  std::smatch m;
  std::string rest = out;
  int docs = 0;
  while (std::regex_search(rest, m, std::regex(R"(docs/[a-z_/-]+\.md)"))) {
    CHECK_MESSAGE(fs::exists(redplan::test::kSourceDir / m.str()), m.str());
    ++docs;
    rest = m.suffix();
  }
  CHECK(docs >= 1);
  // And the analyse report the same.
  const auto r = runRedplan("analyse " + quoted(s.mission) + " " + quoted(s.plan));
  CHECK_FALSE(std::regex_search(r.out, std::regex(R"([A-Za-z0-9_/]+\.(hpp|cpp|h|cc)\b)")));
  CHECK(contains(r.out, "SAT is the share of the 4 requirements the plan meets"));
}
}
