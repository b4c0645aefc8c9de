#include "app/output_plan.hpp"

#include <unistd.h>

#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/types.hpp"
#include "interchange/xdmf.hpp"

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

// "a character device", for messages on an existing output that is not a regular file.
std::string kind_of(fs::file_type type) {
  switch (type) {
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::fifo:
      return "a FIFO (named pipe)";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

// The folder a new file at path is created in: that of the file a symbolic link names, since the
// writers write there and keep the link (write_file_atomically).
std::string folder_of(const std::string& path) {
  const fs::path parent = fs::path(written_path(path)).parent_path();
  return parent.empty() ? "." : parent.string();
}

// The file's name and its temporary's ("<name>.tmp-<pid>-<hex>", core/atomic_file.hpp) must fit
// the folder's limit on a name (NAME_MAX, 255 on most file systems), the whole path PATH_MAX;
// messages show the start of such a name only.
void check_name_length(const std::string& option, const std::string& path,
                       const std::string& folder) {
  const auto shown = [&] {
    return path.size() <= 60 ? named(option, path)
                             : option + " '" + path.substr(0, 40) + "...' (" +
                                   std::to_string(path.size()) + " characters)";
  };
  const long name_max = ::pathconf(folder.c_str(), _PC_NAME_MAX);
  const std::size_t longest_name =
      (name_max > 0 ? static_cast<std::size_t>(name_max) : 255) - kTemporarySuffixLength;
  const std::size_t name = fs::path(written_path(path)).filename().string().size();
  if (name > longest_name)
    throw UsageError(shown() + ": the file name has " + std::to_string(name) +
                     " characters; one in folder '" + folder + "' may have at most " +
                     std::to_string(longest_name) + " (choose a shorter name)");
  const long path_max = ::pathconf(folder.c_str(), _PC_PATH_MAX);
  const std::size_t longest_path =
      (path_max > 0 ? static_cast<std::size_t>(path_max) : 4096) - kTemporarySuffixLength - 1;
  if (path.size() > longest_path)
    throw UsageError(shown() + ": the path is longer than the " + std::to_string(longest_path) +
                     " characters a file's path may have (choose a shorter one)");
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

OutputPlan& OutputPlan::text_output(const std::string& option, const std::string& path) {
  if (!path.empty()) outputs_.push_back({option, path, true});
  return *this;
}

void OutputPlan::check() const {
  std::error_code error;
  for (const Entry& input : inputs_) {
    if (!fs::exists(input.path, error))
      throw UsageError(named(input.option, input.path) + ": no such file");
    if (fs::is_directory(input.path, error))
      throw UsageError(named(input.option, input.path) + ": is a folder, expected a file");
  }
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    const auto& [option, path, written_through] = outputs_[i];
    const fs::file_status status = fs::status(path, error);  // through links: /dev/stdout
    if (fs::is_directory(status))
      throw UsageError(named(option, path) + ": is a folder, expected a file name");
    if (fs::exists(status) && !fs::is_regular_file(status)) {
      // Renaming a temporary over it would replace the device or pipe by a regular file.
      if (!written_through)
        throw UsageError(named(option, path) + ": is " + kind_of(status.type()) +
                         ", not a regular file; this output is written only to a regular file "
                         "(choose a file name)");
      // Written through: nothing is created in its folder.
    } else {
      const std::string folder = folder_of(path);
      if (!fs::is_directory(folder, error))
        throw UsageError(named(option, path) + ": cannot write: folder '" + folder +
                         "' does not exist");
      if (::access(folder.c_str(), W_OK | X_OK) != 0)
        throw UsageError(named(option, path) + ": cannot write: folder '" + folder +
                         "' is not writable");
      check_name_length(option, path, folder);
    }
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

namespace {

template <typename Entries>
std::vector<std::string> paths_of(const Entries& entries) {
  std::vector<std::string> paths;
  for (const auto& entry : entries) paths.push_back(entry.path);
  return paths;
}

}  // namespace

std::vector<std::string> OutputPlan::outputs() const { return paths_of(outputs_); }

std::vector<std::string> OutputPlan::inputs() const { return paths_of(inputs_); }

bool OutputPlan::is_input(const std::string& path) const {
  for (const auto& input : inputs_)
    if (same_file(path, input.path)) return true;
  return false;
}

void plan_state_output(OutputPlan& plan, const std::string& option, const std::string& path) {
  plan.output(option, path);
  if (!path.empty()) plan.output(option + " (its sidecar)", sidecar_path(path));
}

}  // namespace anisogran
