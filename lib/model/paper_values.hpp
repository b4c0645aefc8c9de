// The numbers the paper states (config/paper_values.yaml, compiled in at build time): one source
// for fit's comparison with the paper, predict --paper-table and the workflow's figures.
#pragma once

#include <map>
#include <optional>
#include <string>

namespace anisogran::model {

struct PaperValue {
  double value = 0.0;
  std::optional<double> error;  // the +- the paper gives
  bool approximate = false;     // the paper writes "~"
  std::string where;            // where the paper states it
};

// Every entry of `yaml_text`, by name. Error naming `source`, the entry and what was expected
// for a malformed entry (not a map, no finite value, a negative error, an unknown key).
std::map<std::string, PaperValue> parse_paper_values(const std::string& yaml_text,
                                                     const std::string& source);

// The entry `name` of config/paper_values.yaml; Error for a name it does not have.
const PaperValue& paper_value(const std::string& name);

// As the paper prints it: "0.0425", "≈ 0.2", "1 ± 0.01".
std::string shown(const PaperValue& value);

}  // namespace anisogran::model
