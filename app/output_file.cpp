// SPDX-License-Identifier: BSD-3-Clause
// checkOutputFile (see the header).
#include "app/output_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace redplan::app {

bool checkOutputFile(const std::filesystem::path& file, Diagnostics& diags) {
  namespace fs = std::filesystem;
  if (file.empty()) return true;
  const SourcePos pos{file.string(), 0, 0};
  std::error_code ec;
  if (fs::is_directory(file, ec)) {
    diags.error(pos, "cannot write the output file: it is a directory (give a file name)");
    return false;
  }
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  if (!fs::exists(dir, ec)) {
    diags.error(pos, fmt::format("cannot write the output file: directory '{}' does not exist", dir.string()));
    return false;
  }
  if (!fs::is_directory(dir, ec)) {
    diags.error(pos, fmt::format("cannot write the output file: '{}' is not a directory", dir.string()));
    return false;
  }
  // The writer creates a temporary file beside the target and renames it: try the first step.
  const fs::path probe = dir / fmt::format(".{}.probe.{}", file.filename().string(), ::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) {
    diags.error(pos, fmt::format("cannot write the output file in '{}': {}", dir.string(), std::strerror(errno)));
    return false;
  }
  ::close(fd);
  fs::remove(probe, ec);
  return true;
}

}  // namespace redplan::app
