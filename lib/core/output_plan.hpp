// Every output of a run planned before any work: each tool registers its inputs and outputs
// with the options that name them, and check() refuses, with a UsageError (exit 2) and one line,
// an input that does not exist, an output whose folder is missing or not writable, an output
// that is a folder, two outputs on one path and an output on an input. A run that passes
// check() can only fail to write on a run-time fault (a full disk, a folder removed meanwhile).
#pragma once

#include <string>
#include <vector>

namespace anisogran {

class OutputPlan {
 public:
  // An input file named by option (e.g. "--in"); an empty path (option not given) is skipped.
  OutputPlan& input(const std::string& option, const std::string& path);
  // An output file named by option (e.g. "--csv", "--snapshot 0.7=s.h5", "--table T1 (.md)");
  // an empty path is skipped.
  OutputPlan& output(const std::string& option, const std::string& path);
  // Throws UsageError naming the options and paths of the first problem found.
  void check() const;
  // The planned output paths.
  std::vector<std::string> outputs() const;

 private:
  struct Entry {
    std::string option;
    std::string path;
  };
  std::vector<Entry> inputs_;
  std::vector<Entry> outputs_;
};

}  // namespace anisogran
