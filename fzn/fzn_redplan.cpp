// SPDX-License-Identifier: BSD-3-Clause
// fzn-redplan: Gecode's FlatZinc interpreter with redplan's globals registered (fzn/globals.hpp).
// Same options and output as Gecode's fzn-gecode (MiniZinc drives it through
// share/minizinc/solvers/redplan.msc). Bad input (a parse error, an unknown or malformed
// constraint) prints one error and exits 1; nothing is solved then.
#include <gecode/flatzinc.hh>

#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "fzn/globals.hpp"

namespace {

/// "FILE:LINE:COL: " of the call a redplan poster refused ("FILE: " if it cannot be found).
std::string where(const char* file) {
  std::string text;
  if (std::strcmp(file, "-") != 0) {
    std::ifstream in(file);
    std::ostringstream all;
    all << in.rdbuf();
    text = all.str();
  }
  const auto [line, column] = redplan::fzn::locateCall(text, redplan::fzn::lastRefusedCall());
  if (line == 0) return std::string(file) + ": ";
  return std::string(file) + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

}  // namespace

int main(int argc, char** argv) {
  Gecode::Support::Timer total;
  total.start();
  redplan::fzn::registerFlatZincGlobals();
  Gecode::FlatZinc::FlatZincOptions options("fzn-redplan (Gecode/FlatZinc with redplan globals)");
  options.parse(argc, argv);
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " [options] FILE.fzn   (FILE '-' reads stdin)\n";
    options.help();
    return 1;
  }
  const char* file = argv[1];
  options.name(file);
  Gecode::FlatZinc::Printer printer;
  Gecode::Rnd rnd(static_cast<unsigned int>(options.seed()));
  try {
    Gecode::FlatZinc::FlatZincSpace* space =
        std::strcmp(file, "-") == 0 ? Gecode::FlatZinc::parse(std::cin, printer, std::cerr, nullptr, rnd)
                                    : Gecode::FlatZinc::parse(file, printer, std::cerr, nullptr, rnd);
    if (space == nullptr) return 1;  // the parser has printed the error
    space->createBranchers(printer, space->solveAnnotations(), options, false, std::cerr);
    space->shrinkArrays(printer);
    if (options.output() != nullptr) {
      std::ofstream out(options.output());
      space->run(out, printer, options, total);
    } else {
      space->run(std::cout, printer, options, total);
    }
    delete space;
  } catch (const Gecode::FlatZinc::Error& e) {
    std::cerr << where(file) << "error: " << e.toString() << "\n";
    return 1;
  } catch (const Gecode::Exception& e) {
    std::cerr << file << ": error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
