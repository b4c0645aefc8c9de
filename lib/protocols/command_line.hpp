// Command-line pieces shared by the simulating tools (compress, relax, shear, probe), so each
// option is spelled, documented and checked in one place.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <utility>

#include "engine/relax.hpp"

namespace anisogran {

struct RelaxCommandLine {
  std::string method_word = "damped";
  RelaxCriteria criteria;
  RelaxMethod method() const { return parse_relax_method(method_word); }
};

// --relax-method, --kinetic-tolerance, --force-tolerance, --reference-overlap, --max-relax-steps,
// --check-interval: the equilibrium criterion of engine/relax.hpp.
void add_relax_options(CLI::App& app, RelaxCommandLine& relax);

// "0.70=state.h5" -> (0.70, "state.h5"); throws Error naming the option and the word.
std::pair<double, std::string> parse_value_equals_file(const std::string& word,
                                                       const std::string& option);

// One line: "equilibrium after 12000 steps (E_kin/E_el = 3e-9, max|f|/<f> = 8e-5)".
std::string describe(const RelaxResult& result);

}  // namespace anisogran
