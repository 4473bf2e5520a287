// SPDX-License-Identifier: BSD-3-Clause
// The one options tree of the planner and the one table that describes it.
//
// PlannerOptions is a plain aggregate; code reads its typed fields. Next to it, optionTable() lists
// every option once: dotted name, accessor, default (read from a default-constructed tree), range,
// help and the upstream TemPl configuration key it corresponds to. Everything that sets or shows
// options — CLI flags (app/), TOML config files, upstream TemPl configuration XML, range checks,
// --print-options — is driven by that table, so an option exists in all of them or in none.
// The table holds accessor functions rather than pointers to members because the tree is nested
// (a pointer to member cannot reach `model.semantics.alpha`).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"
#include "common/enum_names.hpp"
#include "cp/model/model_options.hpp"

namespace redplan::search {

/// How the search space is explored (docs/design/search.md).
enum class Strategy {
  Dfs,           ///< depth-first search, stops at the first plan (never proves optimality)
  Bab,           ///< branch and bound on the cost
  RbsLuby,       ///< restarts over branch and bound, Luby fail cutoffs, restart nogoods
  RbsGeometric,  ///< restarts over branch and bound, geometric fail cutoffs, restart nogoods
  Lns,           ///< large neighbourhood search around the best plan, with periodic complete runs
};

/// Option names of the strategies (search.strategy).
inline constexpr std::array<EnumName<Strategy>, 5> kStrategyNames{{{Strategy::Dfs, "dfs"},
                                                                   {Strategy::Bab, "bab"},
                                                                   {Strategy::RbsLuby, "rbs-luby"},
                                                                   {Strategy::RbsGeometric, "rbs-geometric"},
                                                                   {Strategy::Lns, "lns"}}};

/// Which branchers search/ posts on the root (search/branching.hpp).
enum class Branching {
  Staged,        ///< compositions and agents in layer order, then every route layer by layer, times
  ModelDefault,  ///< the model's own default (cp::MissionModel::branchDefault)
  StagedAgentRoutes,  ///< as Staged, but mobile routes agent by agent, then immobile ones from the flow
};

/// Option names of the branchings (search.branching).
inline constexpr std::array<EnumName<Branching>, 3> kBranchingNames{{{Branching::Staged, "staged"},
                                                                     {Branching::ModelDefault, "model-default"},
                                                                     {Branching::StagedAgentRoutes, "staged-agent-routes"}}};

/// Engine, restarts and limits.
struct SearchOptions {
  Strategy strategy = Strategy::Lns;  ///< engine (default measured best: docs/design/search.md "Default strategy")
  double timeLimitSeconds = 60.0;     ///< wall-clock limit [s]; 0 = none
  std::int64_t nodeLimit = 0;         ///< node limit; 0 = none
  std::int64_t failLimit = 0;         ///< fail limit; 0 = none
  std::int64_t threads = 1;           ///< Gecode worker threads (>1: not reproducible)
  std::int64_t restartScale = 100;    ///< fail cutoff scale of the restart sequences
  double geometricBase = 1.5;         ///< base of the geometric cutoff sequence
  std::int64_t nogoodsLimit = 128;    ///< depth up to which restart nogoods are extracted; 0 = none
  std::int64_t commitDistance = 8;    ///< Gecode recomputation commit distance
  std::int64_t adaptiveDistance = 2;  ///< Gecode adaptive recomputation distance
  double lnsRelaxProbability = 0.3;   ///< LNS: probability that a decision is freed
  std::int64_t lnsIterationFails = 200;  ///< LNS: fail limit of one neighbourhood
  std::int64_t lnsProofEvery = 8;     ///< LNS: a complete run (doubling fail limit) every N neighbourhoods
  std::int64_t lnsGrowAfter = 8;      ///< LNS: double the neighbourhood fail limit after N without improvement (0 = never)
  std::int64_t lnsMaxGrowth = 128;    ///< LNS: the neighbourhood fail limit grows to at most this multiple
  double lnsHorizonSlack = 0.25;      ///< LNS: a neighbourhood's horizon <= (1 + this) x the best plan's (< 0: none)
  bool randomTieBreak = false;        ///< break variable-selection ties at random (seeded)
  bool payloadAffinity = true;        ///< staged: payloads stay with their carriers, carriers fetch waiting loads
  bool constructive = true;           ///< LNS: first plan from the constructive greedy (search/constructive.hpp)
  std::int64_t constructiveFails = 1000;  ///< fail budget of the first descent from the greedy's plan
  /// Where the search ends under a leg restriction, search the carry-free relaxation
  /// (cp/model/relaxation.hpp) for a cheaper plan; none proves the answer exact.
  bool relaxationProof = true;
  Branching branching = Branching::Staged;  ///< which branching is posted on the root
  std::string warmStartFile;          ///< plan JSON seeding the search (search/warm_start.hpp); empty = none
};

/// What the outer layer prints and writes.
struct OutputOptions {
  std::string planFile;   ///< plan JSON written atomically at the end and after each improvement
  bool json = false;      ///< print the final summary as JSON on stdout
  bool progress = true;   ///< progress lines on stderr
};

/// The whole tree. The master seed is the only source of randomness of a run.
struct PlannerOptions {
  SearchOptions search;    ///< engine, restarts, limits
  cp::ModelOptions model;  ///< model (ψ, checks, transport flow) and semantics shared with the verifier
  OutputOptions output;    ///< printing and files
  std::uint64_t seed = 1;  ///< master seed
};

/// The value kind of an option (how it is parsed and written to TOML).
enum class OptionKind { Bool, Int, Real, OptionalReal, Choice, Text };

/// One row of the option table.
struct OptionSpec {
  std::string name;       ///< dotted name: "search.time-limit" (section = TOML table)
  std::string alias;      ///< short CLI alias without dashes ("time-limit"), may be empty
  OptionKind kind;        ///< value kind
  double min = 0;         ///< lower bound (Int/Real/OptionalReal)
  double max = 0;         ///< upper bound (Int/Real/OptionalReal)
  std::vector<std::string> choices;  ///< allowed names (Choice)
  std::string help;       ///< one line
  std::string templKey;   ///< path under TransportNetwork/ in an upstream configuration XML, or empty
  /// Current value as text (the same text `set` accepts); empty for an unset OptionalReal.
  std::function<std::string(const PlannerOptions&)> get;
  /// Parse `text` into the tree; returns an error message (empty on success). No range check.
  std::function<std::string(PlannerOptions&, std::string_view text)> set;
  /// Numeric value for range checks (nullopt for non-numeric kinds or an unset optional).
  std::function<std::optional<double>(const PlannerOptions&)> numeric;
};

/// Every option, in display order. Built once.
const std::vector<OptionSpec>& optionTable();

/// The row named `name` (dotted name or alias), or nullptr.
const OptionSpec* findOption(std::string_view name);

/// Set one option from text; on failure adds an error at `pos` and returns false.
bool applyOption(PlannerOptions& options, std::string_view name, std::string_view text,
                 const SourcePos& pos, Diagnostics& diags);

/// Read a TOML config file (one table per section). Unknown keys and bad values are errors.
void loadTomlConfig(const std::filesystem::path& file, PlannerOptions& options, Diagnostics& diags);

/// Read an upstream TemPl configuration XML: keys with a meaning here are applied, every other
/// key gets a warning naming it.
void loadTemplConfig(const std::filesystem::path& file, PlannerOptions& options, Diagnostics& diags);

/// Dispatch on content: XML (first non-blank character '<') or TOML.
void loadConfigFile(const std::filesystem::path& file, PlannerOptions& options, Diagnostics& diags);

/// Range and consistency checks of a complete tree, as errors (pos.file = `origin`).
void checkOptions(const PlannerOptions& options, Diagnostics& diags, const std::string& origin = "");

/// The tree as TOML, every option with its help as a comment; reading it back gives the same tree.
std::string printOptions(const PlannerOptions& options);

/// Stable names of strategies ("dfs", "bab", "rbs-luby", "rbs-geometric", "lns").
std::string_view toString(Strategy s);
std::optional<Strategy> parseStrategy(std::string_view s);

/// A 32-bit seed derived from the master seed for one named use (splitmix64 of seed and stream),
/// so that every random source of a run is independent and reproducible.
std::uint32_t deriveSeed(std::uint64_t masterSeed, std::uint64_t stream);

}  // namespace redplan::search
