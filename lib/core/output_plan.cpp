#include "core/output_plan.hpp"

#include <unistd.h>

#include <filesystem>

#include "core/cli.hpp"

namespace anisogran {

namespace fs = std::filesystem;

namespace {

std::string named(const std::string& option, const std::string& path) {
  return option + " '" + path + "'";
}

// The same file: equal after resolving links, "." and ".." (weakly_canonical), or, for files
// that exist, one file under two names (hard links).
bool same_file(const std::string& a, const std::string& b) {
  std::error_code error_a, error_b;
  const fs::path canonical_a = fs::weakly_canonical(a, error_a);
  const fs::path canonical_b = fs::weakly_canonical(b, error_b);
  if (!error_a && !error_b && canonical_a == canonical_b) return true;
  std::error_code error;
  return fs::exists(a, error) && fs::exists(b, error) && fs::equivalent(a, b, error) && !error;
}

}  // namespace

OutputPlan& OutputPlan::input(const std::string& option, const std::string& path) {
  if (!path.empty()) inputs_.push_back({option, path});
  return *this;
}

OutputPlan& OutputPlan::output(const std::string& option, const std::string& path) {
  if (!path.empty()) outputs_.push_back({option, path});
  return *this;
}

void OutputPlan::check() const {
  std::error_code error;
  for (const auto& [option, path] : inputs_) {
    if (!fs::exists(path, error)) throw UsageError(named(option, path) + ": no such file");
    if (fs::is_directory(path, error))
      throw UsageError(named(option, path) + ": is a folder, expected a file");
  }
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    const auto& [option, path] = outputs_[i];
    if (fs::is_directory(path, error))
      throw UsageError(named(option, path) + ": is a folder, expected a file name");
    const fs::path parent = fs::path(path).parent_path();
    const std::string folder = parent.empty() ? "." : parent.string();
    if (!fs::is_directory(folder, error))
      throw UsageError(named(option, path) + ": cannot write: folder '" + folder +
                       "' does not exist");
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
      throw UsageError(named(option, path) + ": cannot write: folder '" + folder +
                       "' is not writable");
    for (const auto& input : inputs_)
      if (same_file(path, input.path))
        throw UsageError(named(option, path) + ": is the input " + named(input.option, input.path) +
                         "; a tool never writes over its input (choose another output path)");
    for (std::size_t j = 0; j < i; ++j)
      if (same_file(path, outputs_[j].path))
        throw UsageError(named(option, path) + " and " +
                         named(outputs_[j].option, outputs_[j].path) +
                         " are the same file: one output would replace the other");
  }
}

std::vector<std::string> OutputPlan::outputs() const {
  std::vector<std::string> paths;
  for (const Entry& entry : outputs_) paths.push_back(entry.path);
  return paths;
}

}  // namespace anisogran
