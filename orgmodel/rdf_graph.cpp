// SPDX-License-Identifier: BSD-3-Clause
// RdfGraph storage and the raptor2 glue: raptor does the RDF/XML work (incl. the DTD entities the
// upstream ontologies use inside attribute values); we copy its statements into owned strings.
#include "orgmodel/rdf_graph.hpp"

#include <raptor2.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <unordered_set>

namespace redplan::orgmodel {

namespace {

constexpr std::string_view kRdfFirst = "http://www.w3.org/1999/02/22-rdf-syntax-ns#first";
constexpr std::string_view kRdfRest = "http://www.w3.org/1999/02/22-rdf-syntax-ns#rest";
constexpr std::string_view kRdfNil = "http://www.w3.org/1999/02/22-rdf-syntax-ns#nil";

std::string poKey(std::string_view p, std::string_view o) {
  std::string key;
  key.reserve(p.size() + o.size() + 1);
  key.append(p).push_back('\n');
  key.append(o);
  return key;
}

/// Collects statements and the first error of one raptor parse.
struct ParseState {
  RdfGraph* graph = nullptr;
  raptor_parser* parser = nullptr;
  std::uint32_t file = 0;
  std::string sourceName;
  Diagnostics* diags = nullptr;
  bool failed = false;
};

std::string termValue(const raptor_term* t, std::uint32_t file) {
  switch (t->type) {
    case RAPTOR_TERM_TYPE_URI:
      return reinterpret_cast<const char*>(raptor_uri_as_string(t->value.uri));
    case RAPTOR_TERM_TYPE_BLANK:
      return "_:" + std::to_string(file) + ":" +
             std::string(reinterpret_cast<const char*>(t->value.blank.string),
                         t->value.blank.string_len);
    case RAPTOR_TERM_TYPE_LITERAL:
      return std::string(reinterpret_cast<const char*>(t->value.literal.string),
                         t->value.literal.string_len);
    default:
      return {};
  }
}

void onStatement(void* userData, raptor_statement* st) {
  auto* state = static_cast<ParseState*>(userData);
  RdfTriple triple;
  triple.subject = termValue(st->subject, state->file);
  triple.predicate = termValue(st->predicate, state->file);
  triple.object.value = termValue(st->object, state->file);
  switch (st->object->type) {
    case RAPTOR_TERM_TYPE_URI: triple.object.kind = RdfTerm::Kind::Iri; break;
    case RAPTOR_TERM_TYPE_BLANK: triple.object.kind = RdfTerm::Kind::Blank; break;
    default:
      triple.object.kind = RdfTerm::Kind::Literal;
      if (st->object->value.literal.datatype)
        triple.object.datatype = reinterpret_cast<const char*>(
            raptor_uri_as_string(st->object->value.literal.datatype));
  }
  triple.file = state->file;
  if (raptor_locator* loc = raptor_parser_get_locator(state->parser)) triple.line = loc->line;
  state->graph->add(std::move(triple));
}

void onLog(void* userData, raptor_log_message* message) {
  auto* state = static_cast<ParseState*>(userData);
  if (message->level < RAPTOR_LOG_LEVEL_WARN) return;
  SourcePos pos{state->sourceName, 0, 0};
  // libxml2 errors arrive without a locator: the parser's current position is where it stopped.
  const raptor_locator* loc = message->locator;
  if ((!loc || loc->line <= 0) && state->parser) loc = raptor_parser_get_locator(state->parser);
  if (loc) {
    pos.line = loc->line > 0 ? loc->line : 0;
    pos.column = loc->column > 0 ? loc->column : 0;
  }
  std::string text = message->text ? message->text : "unknown parser error";
  // libxml2 names the opening tag's line as 0 when fed from memory; that number only misleads.
  for (auto at = text.find(" line 0"); at != std::string::npos; at = text.find(" line 0"))
    text.erase(at, 7);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  if (message->level == RAPTOR_LOG_LEVEL_WARN) {
    state->diags->warning(pos, "RDF: " + text);
    return;
  }
  // One diagnostic per malformed file: the first error is the cause, the rest are echoes.
  if (!state->failed) state->diags->error(pos, "malformed RDF: " + text);
  state->failed = true;
}

std::string syntaxFor(const std::filesystem::path& file) {
  auto ext = file.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".ttl") return "turtle";
  if (ext == ".nt") return "ntriples";
  if (ext == ".trig") return "trig";
  if (ext == ".nquads") return "nquads";
  if (ext == ".json") return "json";
  return "rdfxml";
}

struct WorldDeleter {
  void operator()(raptor_world* w) const { raptor_free_world(w); }
};
struct ParserDeleter {
  void operator()(raptor_parser* p) const { raptor_free_parser(p); }
};
struct UriDeleter {
  void operator()(raptor_uri* u) const { raptor_free_uri(u); }
};

}  // namespace

std::optional<double> RdfTerm::number() const {
  if (kind != Kind::Literal) return std::nullopt;
  std::string_view s = value;
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  if (s == "true") return 1.0;
  if (s == "false") return 0.0;
  if (s.empty()) return std::nullopt;
  std::string copy(s);
  char* end = nullptr;
  const double v = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size()) return std::nullopt;
  return v;
}

std::uint32_t RdfGraph::addFile(std::string name) {
  files_.push_back(std::move(name));
  return static_cast<std::uint32_t>(files_.size() - 1);
}

void RdfGraph::add(RdfTriple triple) {
  const auto idx = static_cast<std::uint32_t>(triples_.size());
  bySubject_[triple.subject].push_back(idx);
  byPredicate_[triple.predicate].push_back(idx);
  if (!triple.object.isLiteral())
    byPredicateObject_[poKey(triple.predicate, triple.object.value)].push_back(idx);
  triples_.push_back(std::move(triple));
}

void RdfGraph::merge(const RdfGraph& other) {
  const auto offset = static_cast<std::uint32_t>(files_.size());
  for (const auto& f : other.files_) files_.push_back(f);
  for (auto t : other.triples_) {
    t.file += offset;
    add(std::move(t));
  }
}

std::vector<const RdfTriple*> RdfGraph::about(std::string_view subject) const {
  std::vector<const RdfTriple*> out;
  if (auto it = bySubject_.find(std::string(subject)); it != bySubject_.end())
    for (auto i : it->second) out.push_back(&triples_[i]);
  return out;
}

std::vector<const RdfTerm*> RdfGraph::objects(std::string_view subject,
                                              std::string_view predicate) const {
  std::vector<const RdfTerm*> out;
  if (auto it = bySubject_.find(std::string(subject)); it != bySubject_.end())
    for (auto i : it->second)
      if (triples_[i].predicate == predicate) out.push_back(&triples_[i].object);
  return out;
}

const RdfTerm* RdfGraph::object(std::string_view subject, std::string_view predicate) const {
  if (auto it = bySubject_.find(std::string(subject)); it != bySubject_.end())
    for (auto i : it->second)
      if (triples_[i].predicate == predicate) return &triples_[i].object;
  return nullptr;
}

std::vector<const RdfTriple*> RdfGraph::withObject(std::string_view predicate,
                                                   std::string_view object) const {
  std::vector<const RdfTriple*> out;
  if (auto it = byPredicateObject_.find(poKey(predicate, object)); it != byPredicateObject_.end())
    for (auto i : it->second) out.push_back(&triples_[i]);
  return out;
}

std::vector<const RdfTriple*> RdfGraph::withPredicate(std::string_view predicate) const {
  std::vector<const RdfTriple*> out;
  if (auto it = byPredicate_.find(std::string(predicate)); it != byPredicate_.end())
    for (auto i : it->second) out.push_back(&triples_[i]);
  return out;
}

std::vector<const RdfTerm*> RdfGraph::list(std::string_view head) const {
  std::vector<const RdfTerm*> out;
  std::unordered_set<std::string> seen;
  std::string node(head);
  while (node != kRdfNil && seen.insert(node).second) {
    const RdfTerm* first = object(node, kRdfFirst);
    const RdfTerm* rest = object(node, kRdfRest);
    if (!first) break;
    out.push_back(first);
    if (!rest || rest->isLiteral()) break;
    node = rest->value;
  }
  return out;
}

SourcePos RdfGraph::position(const RdfTriple& t) const {
  return {t.file < files_.size() ? files_[t.file] : std::string(), t.line, 0};
}

bool parseRdfText(const std::string& text, const std::string& sourceName, const std::string& syntax,
                  const std::string& baseIri, RdfGraph& graph, Diagnostics& diags) {
  std::unique_ptr<raptor_world, WorldDeleter> world(raptor_new_world());
  if (!world || raptor_world_open(world.get()) != 0) {
    diags.error({sourceName, 0, 0}, "cannot initialise the RDF parser (raptor2)");
    return false;
  }
  ParseState state;
  state.graph = &graph;
  state.file = graph.addFile(sourceName);
  state.sourceName = sourceName;
  state.diags = &diags;
  raptor_world_set_log_handler(world.get(), &state, onLog);

  std::unique_ptr<raptor_parser, ParserDeleter> parser(
      raptor_new_parser(world.get(), syntax.c_str()));
  if (!parser) {
    diags.error({sourceName, 0, 0}, "no RDF parser for syntax '" + syntax + "'");
    return false;
  }
  state.parser = parser.get();
  // Never the network: imports and DTDs are resolved locally or not at all.
  raptor_parser_set_option(parser.get(), RAPTOR_OPTION_NO_NET, nullptr, 1);
  raptor_parser_set_statement_handler(parser.get(), &state, onStatement);

  std::unique_ptr<raptor_uri, UriDeleter> base(
      raptor_new_uri(world.get(), reinterpret_cast<const unsigned char*>(baseIri.c_str())));
  if (!base) {
    diags.error({sourceName, 0, 0}, "invalid base IRI '" + baseIri + "'");
    return false;
  }
  if (raptor_parser_parse_start(parser.get(), base.get()) != 0) {
    if (!state.failed) diags.error({sourceName, 0, 0}, "cannot start the RDF parser");
    return false;
  }
  const int rc = raptor_parser_parse_chunk(
      parser.get(), reinterpret_cast<const unsigned char*>(text.data()), text.size(), 1);
  if (rc != 0 && !state.failed) {
    diags.error({sourceName, 0, 0}, "malformed RDF: the parser gave up");
    state.failed = true;
  }
  return !state.failed;
}

bool parseRdfFile(const std::filesystem::path& file, RdfGraph& graph, Diagnostics& diags) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    diags.error({file.string(), 0, 0}, "cannot open ontology file");
    return false;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  std::error_code ec;
  auto absolute = std::filesystem::absolute(file, ec);
  const std::string base = "file://" + (ec ? file.string() : absolute.string());
  return parseRdfText(buffer.str(), file.string(), syntaxFor(file), base, graph, diags);
}

}  // namespace redplan::orgmodel
