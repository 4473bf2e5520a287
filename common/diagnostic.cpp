// SPDX-License-Identifier: BSD-3-Clause
#include "common/diagnostic.hpp"

#include <fmt/format.h>

namespace redplan {

namespace {
const char* severityName(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}
}  // namespace

std::string Diagnostic::format() const {
  std::string where;
  if (!pos.file.empty()) {
    where = pos.file;
    if (pos.line > 0) {
      where += fmt::format(":{}", pos.line);
      if (pos.column > 0) where += fmt::format(":{}", pos.column);
    }
    where += ": ";
  }
  return fmt::format("{}{}: {}", where, severityName(severity), message);
}

void Diagnostics::error(SourcePos pos, std::string message) {
  add({Severity::Error, std::move(pos), std::move(message)});
}
void Diagnostics::warning(SourcePos pos, std::string message) {
  add({Severity::Warning, std::move(pos), std::move(message)});
}
void Diagnostics::note(SourcePos pos, std::string message) {
  add({Severity::Note, std::move(pos), std::move(message)});
}

void Diagnostics::add(Diagnostic d) {
  if (d.severity == Severity::Error) {
    ++errorCount_;
    if (errorCount_ > errorCap_) return;  // counted, not kept
  }
  items_.push_back(std::move(d));
}

void Diagnostics::append(const Diagnostics& other) {
  for (const auto& d : other.items_) add(d);
  // errors the other list dropped still count here
  if (other.errorCount_ > other.errorCap_) errorCount_ += other.errorCount_ - other.errorCap_;
}

std::string Diagnostics::format() const {
  std::string out;
  for (const auto& d : items_) {
    out += d.format();
    out += '\n';
  }
  if (capReached())
    out += fmt::format("note: {} further errors not shown\n", errorCount_ - errorCap_);
  return out;
}

SourcePos positionOf(const std::string& file, const std::string& text, std::ptrdiff_t offset) {
  SourcePos pos{file, 1, 1};
  if (offset < 0) return {file, 0, 0};
  const auto end = std::min<std::size_t>(static_cast<std::size_t>(offset), text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++pos.line;
      pos.column = 1;
    } else {
      ++pos.column;
    }
  }
  return pos;
}

}  // namespace redplan
