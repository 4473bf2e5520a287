// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the OWL organisation-model reader (RDF/XML parse + inference) on arbitrary
// bytes, through the public loadOrganizationModel on a temporary file (imports not resolved, so
// that one input is one document). Rejection with diagnostics is fine; crashes and hangs are not.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "orgmodel/loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("redplan-owl-fuzz-" + std::to_string(getpid()) + ".owl");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  redplan::orgmodel::LoadOptions options;
  options.resolveImports = false;
  const auto result = redplan::orgmodel::loadOrganizationModel(file.string(), redplan::orgmodel::Catalog{}, options);
  (void)result;
  return 0;
}
