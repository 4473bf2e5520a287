// SPDX-License-Identifier: BSD-3-Clause
// Diagnostics: positioned messages about bad input, collected by every reader and validator.
// Readers never print and never throw for user input; they fill a Diagnostics list and the
// outer layer (app/) prints each entry as `file:line:col: error: message` and exits with 2.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace redplan {

/// How bad a diagnostic is. Errors stop the run; warnings and notes are printed and ignored.
enum class Severity { Error, Warning, Note };

/// A position in an input file. line/column are 1-based; 0 means "unknown".
struct SourcePos {
  std::string file;  ///< path as given by the user (or an IRI for resolved ontologies)
  int line = 0;      ///< 1-based line, 0 if unknown
  int column = 0;    ///< 1-based column, 0 if unknown
};

/// One message about the input.
struct Diagnostic {
  Severity severity = Severity::Error;  ///< error, warning or note
  SourcePos pos;                        ///< where; file may be empty for command-line input
  std::string message;                  ///< one sentence naming the entity, no trailing period needed

  /// `file:line:col: error: message` (parts that are unknown are left out).
  [[nodiscard]] std::string format() const;
};

/// An ordered list of diagnostics with a cap on the number of errors kept.
class Diagnostics {
 public:
  explicit Diagnostics(std::size_t errorCap = 50) : errorCap_(errorCap) {}

  void error(SourcePos pos, std::string message);    ///< add an error (dropped beyond the cap)
  void warning(SourcePos pos, std::string message);  ///< add a warning
  void note(SourcePos pos, std::string message);     ///< add a note
  void add(Diagnostic d);                            ///< add any diagnostic
  void append(const Diagnostics& other);             ///< add all of another list

  [[nodiscard]] bool hasErrors() const { return errorCount_ > 0; }          ///< any error?
  [[nodiscard]] std::size_t errorCount() const { return errorCount_; }      ///< errors seen (incl. dropped)
  [[nodiscard]] const std::vector<Diagnostic>& items() const { return items_; }  ///< kept entries
  [[nodiscard]] bool capReached() const { return errorCount_ > errorCap_; }  ///< were errors dropped?
  /// All entries formatted, one per line, plus a final line if errors were dropped.
  [[nodiscard]] std::string format() const;

 private:
  std::vector<Diagnostic> items_;
  std::size_t errorCap_;
  std::size_t errorCount_ = 0;
};

/// Line and column (1-based) of a byte offset in a text, for parsers that report offsets (pugixml).
SourcePos positionOf(const std::string& file, const std::string& text, std::ptrdiff_t offset);

}  // namespace redplan
