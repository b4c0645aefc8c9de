// Every output of a run planned before any work: each tool registers its inputs and outputs
// with the options that name them, and check() refuses, with a UsageError (exit 2) and one line,
// an input that does not exist, an output whose folder is missing or not writable, an output
// that is a folder, an output that exists and is not a regular file (a device, a FIFO, a socket;
// except a text output, which is written through it), two outputs on one path and an output on
// an input. A run that passes
// check() can only fail to write on a run-time fault (a full disk, a folder removed meanwhile).
#pragma once

#include <string>
#include <vector>

namespace anisogran {

class OutputPlan {
 public:
  // An input file named by option (e.g. "--in"); an empty path (option not given) is skipped.
  OutputPlan& input(const std::string& option, const std::string& path);
  // An output file named by option (e.g. "--snapshot 0.7=s.h5", "--table T1 (.md)"); an empty
  // path is skipped. It is written as a temporary renamed over path, so a path that exists and
  // is not a regular file (/dev/full, a FIFO) is refused rather than replaced.
  OutputPlan& output(const std::string& option, const std::string& path);
  // A text output (CSV) that may also go to a FIFO or a character device (/dev/stdout,
  // /dev/null): a path that exists and is one of those is written through (write_text_output,
  // core/atomic_file.hpp), with no temporary and no rename.
  OutputPlan& text_output(const std::string& option, const std::string& path);
  // Throws UsageError naming the options and paths of the first problem found.
  void check() const;
  // The planned output paths.
  std::vector<std::string> outputs() const;
  // The planned input paths.
  std::vector<std::string> inputs() const;
  // Whether path is one of the inputs (the same file, see check()).
  bool is_input(const std::string& path) const;

 private:
  struct Entry {
    std::string option;
    std::string path;
    bool written_through = false;  // a text output: a FIFO or a device is written through
  };
  std::vector<Entry> inputs_;
  std::vector<Entry> outputs_;
};

// A packing state written as every tool writes it (interchange/state_output.hpp): the state
// under `option` and its XDMF sidecar beside it (interchange/xdmf.hpp), "<option> (its sidecar)".
void plan_state_output(OutputPlan& plan, const std::string& option, const std::string& path);

}  // namespace anisogran
