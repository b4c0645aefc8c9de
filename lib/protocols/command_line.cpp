#include "protocols/command_line.hpp"

#include <cmath>
#include <sstream>

namespace anisogran {

void add_relax_options(CLI::App& app, RelaxCommandLine& relax) {
  app.add_option("--relax-method", relax.method_word,
                 "relaxation: damped (the scene's dynamics) or fire (FIRE minimisation)")
      ->check(CLI::IsMember({"damped", "fire"}))
      ->capture_default_str();
  app.add_option("--kinetic-tolerance", relax.criteria.kinetic_ratio,
                 "equilibrium when E_kin/E_el is below this ...")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--force-tolerance", relax.criteria.force_ratio,
                 "... and max|f_i| / mean contact force is below this")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--reference-overlap", relax.criteria.reference_overlap,
                 "floor of both denominators below jamming: a contact at this overlap / <r>")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--max-relax-steps", relax.criteria.max_steps,
                 "give up relaxing after this many steps")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--check-interval", relax.criteria.check_interval,
                 "steps between two checks of the equilibrium criterion")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

std::pair<double, std::string> parse_value_equals_file(const std::string& word,
                                                       const std::string& option) {
  const auto equals = word.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == word.size())
    throw Error(option + " '" + word + "': expected VALUE=FILE, e.g. 0.70=state.h5");
  const std::string number = word.substr(0, equals);
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != number.size() || !std::isfinite(value))
    throw Error(option + " '" + word + "': '" + number + "' is not a number");
  return {value, word.substr(equals + 1)};
}

std::string describe(const RelaxResult& result) {
  std::ostringstream text;
  text << (result.stopped_by == RelaxStop::equilibrium ? "equilibrium" : "step limit reached")
       << " after " << result.steps << " steps (E_kin/E_el = " << result.ratios.kinetic_ratio
       << ", max|f|/<f> = " << result.ratios.force_ratio << ")";
  return text.str();
}

}  // namespace anisogran
