// SPDX-License-Identifier: BSD-3-Clause
// End-to-end tests of the HTML plan viewer (`redplan view`, `redplan solve --view`) in a real
// browser: headless Chromium (Debian's `chromium`, scripts/install-deps.sh) loads each page from
// disk with every host name unresolvable, dumps the DOM after the scripts ran and writes a
// screenshot. The tests count the page's data attributes against the plan file and the mission,
// require that the page logged nothing (no error, no failed load), and that the screenshot is not
// blank. Without chromium they skip loudly.
#include <doctest/doctest.h>
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

#include "cp/plan/plan_loading.hpp"
#include "test/shell_run.hpp"
#include "test/corpus.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using redplan::test::kCorpusDir;
using redplan::test::kMissionsDir;
using redplan::test::kRedplanExe;

namespace {

using Run = redplan::test::ShellRun;
Run shell(const std::string& cmd) { return redplan::test::runShell(cmd); }

/// A per-process scratch directory (ctest -j runs test cases in parallel), removed at exit.
struct ScratchDir {
  fs::path path = fs::temp_directory_path() / ("redplan_view_test_" + std::to_string(getpid()));
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

fs::path scratch(const std::string& name) {
  static const ScratchDir dir;
  const fs::path& d = dir.path;
  fs::create_directories(d);
  const fs::path p = d / name;
  fs::remove_all(p);
  return p;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json readJson(const fs::path& p) { return nlohmann::json::parse(readText(p)); }

std::string redplanCmd(const std::string& args) { return kRedplanExe.string() + " " + args; }

/// The chromium executable, or empty if it is not installed.
std::string chromium() {
  const Run r = shell("command -v chromium 2>/dev/null");
  if (r.code != 0) return {};
  std::string path = r.out;
  while (!path.empty() && (path.back() == '\n' || path.back() == ' ')) path.pop_back();
  return path;
}

#define REQUIRE_CHROMIUM(exe)                                                                  \
  const std::string exe = chromium();                                                           \
  if (exe.empty()) {                                                                            \
    MESSAGE("SKIPPED: chromium not installed (scripts/install-deps.sh installs it)");          \
    return;                                                                                     \
  }

/// What the browser made of a page.
struct Browsed {
  std::string dom;                      ///< the DOM after the page's scripts ran
  std::vector<std::string> console;     ///< every console message the page produced
  fs::path screenshot;                  ///< PNG of the viewport
};

/// The DOM without its <script> elements: their text (the viewer's code, the plan's data) names
/// the data attributes too, and only elements count.
std::string withoutScripts(const std::string& dom) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const auto open = dom.find("<script", at);
    if (open == std::string::npos) break;
    const auto close = dom.find("</script>", open);
    REQUIRE(close != std::string::npos);
    out.append(dom, at, open - at);
    at = close + 9;
  }
  out.append(dom, at, std::string::npos);
  return out;
}

/// Load `page` in headless chromium (no network: every host resolves to nothing), dump its DOM
/// and take a 1400x1700 screenshot in the same run.
Browsed browse(const std::string& exe, const fs::path& page, const std::string& fragment = "") {
  Browsed b;
  b.screenshot = fs::path(page).replace_extension(".png");
  const fs::path err = fs::path(page).replace_extension(".stderr");
  const fs::path profile = fs::path(page).replace_extension(".profile");
  fs::remove(b.screenshot);
  const std::string cmd = exe +
                          " --headless --no-sandbox --disable-gpu --no-first-run --no-default-browser-check"
                          " --disable-extensions --disable-background-networking --disable-component-update"
                          " --disable-sync --disable-dev-shm-usage --hide-scrollbars"
                          " --host-resolver-rules='MAP * ~NOTFOUND'"
                          " --enable-logging=stderr --v=0 --user-data-dir=" + profile.string() +
                          " --window-size=1400,1700 --screenshot=" + b.screenshot.string() +
                          " --dump-dom 'file://" + fs::absolute(page).string() + fragment + "' 2>" + err.string();
  const Run r = shell(cmd);
  CHECK(r.code == 0);
  b.dom = withoutScripts(r.out);
  std::istringstream lines(readText(err));
  for (std::string line; std::getline(lines, line);)
    if (line.find(":CONSOLE") != std::string::npos) b.console.push_back(line);
  fs::remove_all(profile);
  return b;
}

/// Values of attribute `name` over the DOM, with their multiplicity.
std::map<std::string, int> attributeValues(const std::string& dom, const std::string& name) {
  std::map<std::string, int> values;
  const std::regex re(" " + name + "=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), re); it != std::sregex_iterator(); ++it)
    ++values[(*it)[1].str()];
  return values;
}

std::set<std::string> keys(const std::map<std::string, int>& m) {
  std::set<std::string> s;
  for (const auto& [k, n] : m) s.insert(k);
  return s;
}

/// Every value occurs exactly once.
bool eachOnce(const std::map<std::string, int>& m) {
  for (const auto& [k, n] : m)
    if (n != 1) return false;
  return true;
}

/// A decoded PNG's pixel statistics: how many pixels differ from the most common colour, and
/// how many distinct colours there are (a blank page has one).
struct PixelStats {
  long width = 0, height = 0, offBackground = 0, colours = 0;
};

PixelStats pixelStats(const fs::path& file) {
  PixelStats s;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, file.c_str())) return s;
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return s;
  s.width = image.width;
  s.height = image.height;
  std::map<unsigned, long> counts;
  for (std::size_t i = 0; i + 2 < pixels.size(); i += 3)
    ++counts[(unsigned(pixels[i]) << 16) | (unsigned(pixels[i + 1]) << 8) | pixels[i + 2]];
  long most = 0;
  for (const auto& [c, n] : counts) most = std::max(most, n);
  s.offBackground = s.width * s.height - most;
  s.colours = static_cast<long>(counts.size());
  return s;
}

/// Agents of the mission (under the plan's options) that are mobile.
std::set<std::string> mobileAgents(const fs::path& mission) {
  redplan::cp::MissionSource source;
  source.missionFile = mission.string();
  const auto loaded = redplan::cp::loadMissionFor(source, redplan::cp::SemanticOptions{});
  REQUIRE(loaded.mission);
  std::set<std::string> mobile;
  for (const auto& a : loaded.mission->agents())
    if (a.mobile) mobile.insert(a.name);
  return mobile;
}

/// The page's counts agree with the plan file: one route per mobile agent that moves, one row
/// per agent of the plan, one table entry per requirement of the plan; it finished drawing,
/// raised no error and logged nothing; the screenshot shows something.
void checkPageAgainstPlan(const Browsed& b, const fs::path& mission, const fs::path& planFile) {
  const auto htmlAt = b.dom.find("<html");
  REQUIRE(htmlAt != std::string::npos);
  const std::string htmlTag = b.dom.substr(htmlAt, b.dom.find('>', htmlAt) + 1 - htmlAt);
  CHECK_MESSAGE(htmlTag.find("data-viewer-ready=\"true\"") != std::string::npos, htmlTag);
  CHECK_MESSAGE(htmlTag.find("data-viewer-error") == std::string::npos, htmlTag);
  CHECK_MESSAGE(b.console.empty(), "console: " << (b.console.empty() ? "" : b.console.front()));
  const auto plan = readJson(planFile);
  const auto mobile = mobileAgents(mission);
  std::set<std::string> planAgents, moving, requirementIds;
  for (const auto& a : plan["agents"]) {
    const std::string name = a["agent"];
    planAgents.insert(name);
    if (a["route"].size() > 1 && mobile.count(name)) moving.insert(name);
  }
  for (const auto& r : plan["requirements"]) requirementIds.insert(std::to_string(r["id"].get<int>()));
  REQUIRE(!planAgents.empty());
  const auto routes = attributeValues(b.dom, "data-route");
  const auto rows = attributeValues(b.dom, "data-row");
  const auto entries = attributeValues(b.dom, "data-requirement");
  CHECK(eachOnce(routes));
  CHECK(eachOnce(rows));
  CHECK(eachOnce(entries));
  CHECK(keys(routes) == moving);
  CHECK(keys(rows) == planAgents);
  CHECK(keys(entries) == requirementIds);
  REQUIRE(fs::exists(b.screenshot));
  const auto px = pixelStats(b.screenshot);
  CHECK(px.width == 1400);
  CHECK(px.height == 1700);
  // A blank page has one colour; the viewer draws panels, text, routes and bars in many.
  CHECK(px.offBackground > px.width * px.height / 10);
  CHECK(px.colours >= 64);
}

/// Some <tag> element with `attribute` (name="value") has the class `cls`.
bool hasClass(const std::string& dom, const std::string& tag, const std::string& attribute, const std::string& cls) {
  const std::regex element("<" + tag + " [^>]*>"), badClass(" class=\"([^\"]* )?" + cls + "[ \"]");
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), element); it != std::sregex_iterator(); ++it) {
    const std::string e = it->str();
    if (e.find(" " + attribute) != std::string::npos && std::regex_search(e, badClass)) return true;
  }
  return false;
}
/// ... marked as the place of a violation.
bool marked(const std::string& dom, const std::string& tag, const std::string& attribute) {
  return hasClass(dom, tag, attribute, "bad");
}
/// ... lit by the current selection.
bool highlighted(const std::string& dom, const std::string& tag, const std::string& attribute) {
  return hasClass(dom, tag, attribute, "hl");
}

std::string tiny(const std::string& f) { return (kMissionsDir / "tiny" / f).string(); }

}  // namespace

TEST_SUITE("app") {
TEST_CASE("view: the paper mission's page from solve --view loads cleanly and shows every route, agent and requirement") {
  REQUIRE_CHROMIUM(exe);
  const fs::path mission = kMissionsDir / "paper" / "lunar-transterra.xml";
  const fs::path plan = scratch("paper.json"), page = scratch("paper.html");
  const Run r = shell(redplanCmd("solve " + mission.string() + " --time-limit 3 --out " + plan.string() + " --view " +
                              page.string() + " 2>/dev/null"));
  REQUIRE(r.code == 0);
  REQUIRE(fs::exists(page));
  CHECK(shell(redplanCmd("verify " + mission.string() + " " + plan.string() + " -q 2>/dev/null")).code == 0);
  const Browsed b = browse(exe, page);
  checkPageAgainstPlan(b, mission, plan);
  CHECK(b.dom.find("latitude/longitude") != std::string::npos);
  CHECK(b.dom.find("verified: valid") != std::string::npos);
  // the paper plan moves payloads on carriers: they are drawn on their carriers' legs
  CHECK(!attributeValues(b.dom, "data-carried").empty());
}

TEST_CASE("view: a cartesian mission renders, and the page names no http or https resource") {
  REQUIRE_CHROMIUM(exe);
  const fs::path page = scratch("relay.html");
  const std::string mission = tiny("relay-three-sites.xml"), plan = tiny("relay-three-sites.plan.json");
  REQUIRE(shell(redplanCmd("view " + mission + " " + plan + " -o " + page.string() + " 2>/dev/null")).code == 0);
  const std::string html = readText(page);
  // Nothing to fetch: no URL scheme at all, no element or style that loads anything.
  for (const char* needle : {"http:", "https:", "src=", "href=", "url(", "@import", "<link", "<iframe"})
    CHECK_MESSAGE(html.find(needle) == std::string::npos, needle);
  const Browsed b = browse(exe, page);
  checkPageAgainstPlan(b, mission, plan);
  CHECK(b.dom.find("cartesian x/y") != std::string::npos);
  // The hand-written plan states no restriction and no caps: no such list.
  CHECK(attributeValues(b.dom, "data-restriction").empty());
  CHECK(std::regex_search(b.dom, std::regex("<div id=\"restrictions\" hidden")));

  // Highlighting across the views and the time slider, driven by the page's link fragment (the
  // same code a click runs): SherpaTT#1 at 3000 s, on its way depot -> siteB carrying Payload#2.
  const Browsed lit = browse(exe, page, "#agent=SherpaTT%231&t=3000");
  CHECK(lit.console.empty());
  CHECK(std::regex_search(lit.dom, std::regex("<body class=\"focus\"")));
  CHECK(highlighted(lit.dom, "g", "data-route=\"SherpaTT#1\""));   // map
  CHECK(highlighted(lit.dom, "g", "data-row=\"SherpaTT#1\""));     // timeline
  CHECK(highlighted(lit.dom, "tr", "data-requirement=\"0\""));     // table: the requirements it serves
  CHECK(highlighted(lit.dom, "tr", "data-requirement=\"3\""));
  CHECK(!highlighted(lit.dom, "tr", "data-requirement=\"1\""));    // ... and not the others
  CHECK(!highlighted(lit.dom, "g", "data-route=\"SherpaTT#0\""));
  CHECK(!highlighted(lit.dom, "g", "data-row=\"SherpaTT#0\""));
  CHECK(lit.dom.find("t = 0:50:00 (3,000 s)") != std::string::npos);
  CHECK(std::regex_search(lit.dom, std::regex("<b>depot → siteB: </b><span[^>]*>SherpaTT#1</span><span[^>]*>Payload#2</span>")));
}

TEST_CASE("view: a latitude/longitude corpus mission renders") {
  REQUIRE_CHROMIUM(exe);
  REDPLAN_SKIP_WITHOUT_CORPUS();
  const fs::path mission = kCorpusDir / "templ/test/data/scenarios/should_succeed/0.xml";
  const fs::path plan = scratch("corpus0.json"), page = scratch("corpus0.html");
  const int solved = shell(redplanCmd("solve " + mission.string() + " --time-limit 2 --out " + plan.string() +
                                      " --view " + page.string() + " 2>/dev/null")).code;
  REQUIRE((solved == 0 || solved == 8));  // a plan: exit 0, or 8 when best only under the model's restrictions
  const Browsed b = browse(exe, page);
  checkPageAgainstPlan(b, mission, plan);
  CHECK(b.dom.find("latitude/longitude") != std::string::npos);
}

TEST_CASE("view: an invalid plan is drawn with the verifier's violations listed and marked where they happen") {
  REQUIRE_CHROMIUM(exe);
  const std::string mission = tiny("relay-three-sites.xml");
  auto plan = readJson(tiny("relay-three-sites.plan.json"));
  // Take one Payload off requirement 1 (siteA needs two) and make the first leg impossibly fast.
  auto& req1 = plan["requirements"][1];
  REQUIRE(req1["id"] == 1);
  REQUIRE(req1["agents"].size() >= 2);
  req1["agents"].erase(req1["agents"].begin());
  auto& leg = plan["legs"][0];
  leg["arrival"] = leg["departure"].get<double>() + 1.0;
  for (auto& a : plan["agents"])
    for (std::size_t k = 1; k < a["route"].size(); ++k)
      if (a["route"][k - 1]["departure"] == leg["departure"] && a["route"][k]["location"] == leg["to"])
        a["route"][k]["arrival"] = leg["arrival"];
  const fs::path planFile = scratch("invalid.json"), page = scratch("invalid.html");
  std::ofstream(planFile) << plan.dump(2);
  const Run v = shell(redplanCmd("verify " + mission + " " + planFile.string() + " -q 2>/dev/null"));
  REQUIRE(v.code == 1);
  const long violations = std::count(v.out.begin(), v.out.end(), '\n');
  REQUIRE(violations >= 2);
  REQUIRE(v.out.find("requirement 1") != std::string::npos);
  REQUIRE(shell(redplanCmd("view " + mission + " " + planFile.string() + " -o " + page.string() + " 2>/dev/null")).code == 0);
  const Browsed b = browse(exe, page);
  checkPageAgainstPlan(b, mission, planFile);
  CHECK(b.dom.find("INVALID") != std::string::npos);
  // every violation is listed, and the elements they name are marked
  CHECK(static_cast<long>(attributeValues(b.dom, "data-violation").size()) == violations);
  CHECK(marked(b.dom, "tr", "data-requirement=\"1\""));
  CHECK(!marked(b.dom, "tr", "data-requirement=\"0\""));
  CHECK(marked(b.dom, "line", "data-leg=\"0\""));  // the route segment on the map
  CHECK(marked(b.dom, "rect", "data-leg=\"0\""));  // the leg bar on the timeline
}

TEST_CASE("view: a bad output path fails at once with exit 2 and writes nothing") {
  const fs::path missing = scratch("no-such-dir") / "page.html";
  const std::string mission = tiny("relay-three-sites.xml"), plan = tiny("relay-three-sites.plan.json");
  const fs::path err = scratch("bad-path.stderr");
  CHECK(shell(redplanCmd("view " + mission + " " + plan + " -o " + missing.string() + " 2>" + err.string())).code == 2);
  CHECK(readText(err).find("error: cannot write") != std::string::npos);
  CHECK(shell(redplanCmd("solve " + mission + " --time-limit 30 --view " + missing.string() + " 2>/dev/null")).code == 2);
  CHECK(!fs::exists(missing));
}
}  // TEST_SUITE

TEST_SUITE("app") {
TEST_CASE("view: a restricted status lists its restrictions and caps from the plan file") {
  REQUIRE_CHROMIUM(exe);
  const std::string mission = tiny("relay-three-sites.xml");
  // The hand-written plan, stated as a restricted run would state it (the plan file's keys
  // `restrictions` and `caps`, docs/plan-format.md); the assignment is unchanged and valid.
  auto plan = readJson(tiny("relay-three-sites.plan.json"));
  plan["status"] = "optimal-under-restriction";
  plan["restrictions"] = nlohmann::json::array(
      {{{"id", "one-leg-per-gap"}, {"text", "at most one leg per agent between consecutive timepoints"}},
       {{"id", "timepoint-order"}, {"text", "one timepoint order of the 2 the network allows"}}});
  plan["caps"] = {{"psi_mobile", 1}, {"psi_immobile", 0}};
  const fs::path planFile = scratch("restricted.json"), page = scratch("restricted.html");
  std::ofstream(planFile) << plan.dump(2);
  REQUIRE(shell(redplanCmd("verify " + mission + " " + planFile.string() + " -q 2>/dev/null")).code == 0);
  REQUIRE(shell(redplanCmd("view " + mission + " " + planFile.string() + " -o " + page.string() + " 2>/dev/null")).code == 0);
  const Browsed b = browse(exe, page);
  checkPageAgainstPlan(b, mission, planFile);
  const auto listed = attributeValues(b.dom, "data-restriction");
  CHECK(eachOnce(listed));
  CHECK(keys(listed) == std::set<std::string>{"one-leg-per-gap", "timepoint-order"});
  for (const auto& r : plan["restrictions"]) CHECK(b.dom.find(r["text"].get<std::string>()) != std::string::npos);
  CHECK(b.dom.find("optimal-under-restriction (2 restrictions)") != std::string::npos);
  CHECK(b.dom.find("caps: psi_mobile 1, psi_immobile 0") != std::string::npos);
  CHECK(std::regex_search(b.dom, std::regex("<div id=\"restrictions\">")));  // shown (not hidden)
}
}  // TEST_SUITE
