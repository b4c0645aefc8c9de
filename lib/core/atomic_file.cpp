#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>
#include <utility>

#include "core/types.hpp"

namespace anisogran {

namespace fs = std::filesystem;

namespace {

std::string temporary_path_for(const std::string& path) {
  std::random_device device;
  std::ostringstream name;
  name << path << ".tmp-" << ::getpid() << "-" << std::hex << device() << device();
  return name.str();
}

// The temporaries that exist (being written, or written and waiting for their group's commit),
// for the signal handler: a kill (SIGINT, SIGTERM, SIGHUP) removes them before the process dies of
// the signal, so no "<path>.tmp-..." stays behind. The names are copied into the slots outside the
// handler, which only reads them. A run with more temporaries at once than slots leaves the rest
// unguarded (remove_stale_temporaries clears them later).
constexpr std::size_t kTemporarySlots = 1024;
char* volatile g_temporaries[kTemporarySlots];

extern "C" void remove_temporaries_and_reraise(int signal_number) {
  for (std::size_t i = 0; i < kTemporarySlots; ++i)
    if (char* name = g_temporaries[i]) ::unlink(name);  // async-signal-safe
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

void install_signal_handlers_once() {
  static const bool installed = [] {
    for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction previous {};
      ::sigaction(signal_number, nullptr, &previous);
      if (previous.sa_handler != SIG_DFL) continue;  // ignored or handled by someone else
      struct sigaction action {};
      action.sa_handler = remove_temporaries_and_reraise;
      sigemptyset(&action.sa_mask);
      ::sigaction(signal_number, &action, nullptr);
    }
    return true;
  }();
  (void)installed;
}

// Registers a temporary for the handler while it exists (from before its creation until it is
// renamed or removed); movable, so that a deferred temporary stays registered in its group.
class TemporaryGuard {
 public:
  explicit TemporaryGuard(const std::string& temporary) {
    install_signal_handlers_once();
    for (std::size_t i = 0; i < kTemporarySlots; ++i)
      if (g_temporaries[i] == nullptr) {
        char* name = ::strdup(temporary.c_str());
        if (name == nullptr) return;  // out of memory: not guarded
        std::atomic_signal_fence(std::memory_order_seq_cst);
        g_temporaries[i] = name;
        slot_ = static_cast<int>(i);
        return;
      }
  }
  ~TemporaryGuard() { release(); }
  TemporaryGuard(TemporaryGuard&& other) noexcept : slot_(std::exchange(other.slot_, -1)) {}
  TemporaryGuard& operator=(TemporaryGuard&& other) noexcept {
    if (this != &other) {
      release();
      slot_ = std::exchange(other.slot_, -1);
    }
    return *this;
  }
  TemporaryGuard(const TemporaryGuard&) = delete;
  TemporaryGuard& operator=(const TemporaryGuard&) = delete;

  void release() {
    if (slot_ < 0) return;
    char* name = g_temporaries[slot_];
    g_temporaries[slot_] = nullptr;
    std::atomic_signal_fence(std::memory_order_seq_cst);
    std::free(name);
    slot_ = -1;
  }

 private:
  int slot_ = -1;
};

// The open OutputGroup's state (one at a time, one thread).
struct Deferred {
  std::string temporary;  // written and flushed
  std::string target;     // what it is renamed to (through links)
  std::string path;       // as the caller named it, for messages
  TemporaryGuard guard;
};
struct GroupState {
  std::vector<Deferred> deferred;
  std::vector<std::string> written_at_once;  // removed by discard()
  std::vector<std::function<void()>> after_commit;
};
GroupState* g_group = nullptr;

enum class Timing { deferred, at_once_removed_on_failure, at_once_kept };
Timing g_timing = Timing::deferred;

void remove_deferred(GroupState& group) {
  for (Deferred& file : group.deferred) {
    std::error_code ignored;
    fs::remove(file.temporary, ignored);
    file.guard.release();
  }
  group.deferred.clear();
}

// fsync so that the rename cannot be made durable before the data are.
void flush_to_disk(const std::string& path) {
  const int descriptor = ::open(path.c_str(), O_RDONLY);
  if (descriptor < 0)
    throw Error("cannot reopen '" + path + "' to flush it: " + std::strerror(errno));
  const int status = ::fsync(descriptor);
  const int saved_errno = errno;
  ::close(descriptor);
  if (status != 0)
    throw Error("cannot flush '" + path + "' to disk: " + std::strerror(saved_errno));
}

// The rename itself is durable once the folder's entry is on disk. A failure here leaves a
// complete file in place, so it is not reported.
void flush_folder(const fs::path& folder) {
  const int descriptor = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (descriptor >= 0) {
    ::fsync(descriptor);
    ::close(descriptor);
  }
}

// Whether path exists and is neither a regular file nor a folder (through links: /dev/stdout).
bool is_special_file(const std::string& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  return fs::exists(status) && !fs::is_regular_file(status) && !fs::is_directory(status);
}

}  // namespace

void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& temporary_path)>& write) {
  if (is_special_file(path))
    throw Error(path +
                ": cannot write: it is not a regular file (a device, FIFO or socket), and it is "
                "not replaced");
  // A link is kept: the temporary is renamed over the file it names, in that file's folder.
  const std::string target = written_path(path);
  const fs::path folder = fs::path(target).parent_path();
  if (!folder.empty() && !fs::is_directory(folder))
    throw Error(path + ": cannot write: folder '" + folder.string() + "' does not exist");
  if (fs::is_directory(target)) throw Error(path + ": cannot write: it is a folder");

  const std::string temporary = temporary_path_for(target);
  TemporaryGuard guard(temporary);
  try {
    write(temporary);
    flush_to_disk(temporary);
    if (g_group != nullptr && g_timing == Timing::deferred) {
      // A file the run writes again replaces its earlier version: one temporary per target.
      auto& deferred = g_group->deferred;
      for (auto it = deferred.begin(); it != deferred.end(); ++it)
        if (it->target == target) {
          std::error_code ignored;
          fs::remove(it->temporary, ignored);
          deferred.erase(it);
          break;
        }
      deferred.push_back(Deferred{temporary, target, path, std::move(guard)});
      return;
    }
    std::error_code error;
    fs::rename(temporary, target, error);
    if (error)
      throw Error(path + ": cannot rename the temporary '" + temporary +
                  "' to it: " + error.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  if (g_group != nullptr && g_timing == Timing::at_once_removed_on_failure)
    g_group->written_at_once.push_back(target);
  flush_folder(folder);
}

OutputGroup::OutputGroup() {
  if (g_group != nullptr) throw Error("internal: an OutputGroup is already open");
  g_group = new GroupState;
}

OutputGroup::~OutputGroup() {
  if (g_group == nullptr) return;
  remove_deferred(*g_group);
  delete g_group;
  g_group = nullptr;
}

void OutputGroup::commit() {
  GroupState& group = *g_group;
  std::vector<std::string> renamed;
  for (std::size_t i = 0; i < group.deferred.size(); ++i) {
    Deferred& file = group.deferred[i];
    std::error_code error;
    fs::rename(file.temporary, file.target, error);
    if (error) {
      const std::string message = file.path + ": cannot rename the temporary '" + file.temporary +
                                  "' to it: " + error.message() +
                                  "; none of the run's outputs is kept";
      std::error_code ignored;
      for (const std::string& done : renamed) fs::remove(done, ignored);
      discard();  // the temporaries not yet renamed, and the files written at once
      throw Error(message);
    }
    file.guard.release();
    renamed.push_back(file.target);
  }
  group.deferred.clear();
  std::vector<fs::path> folders;
  for (const std::string& target : renamed) {
    const fs::path folder = fs::path(target).parent_path();
    if (std::find(folders.begin(), folders.end(), folder) == folders.end()) {
      folders.push_back(folder);
      flush_folder(folder);
    }
  }
  group.written_at_once.clear();
  auto actions = std::move(group.after_commit);
  group.after_commit.clear();
  for (const auto& action : actions) action();
}

void OutputGroup::discard() {
  GroupState& group = *g_group;
  remove_deferred(group);
  std::error_code ignored;
  for (const std::string& file : group.written_at_once) fs::remove(file, ignored);
  group.written_at_once.clear();
  group.after_commit.clear();
}

WriteAtOnce::WriteAtOnce(OnFailure on_failure) : previous_(static_cast<int>(g_timing)) {
  g_timing =
      on_failure == OnFailure::remove ? Timing::at_once_removed_on_failure : Timing::at_once_kept;
}

WriteAtOnce::~WriteAtOnce() { g_timing = static_cast<Timing>(previous_); }

void after_commit(std::function<void()> action) {
  if (g_group == nullptr)
    action();
  else
    g_group->after_commit.push_back(std::move(action));
}

std::string written_content(const std::string& path) {
  if (g_group == nullptr) return path;
  const std::string target = written_path(path);
  for (const Deferred& file : g_group->deferred)
    if (file.target == target) return file.temporary;
  return path;
}

std::string written_path(const std::string& path) {
  fs::path target(path);
  std::error_code error;
  for (int depth = 0; depth < 40 && fs::is_symlink(target, error); ++depth) {  // 40: ELOOP's
    const fs::path next = fs::read_symlink(target, error);
    if (error) break;
    target = next.is_absolute() ? next : target.parent_path() / next;
  }
  return target.string();
}

void write_text_output(const std::string& path,
                       const std::function<void(const std::string& target_path)>& write) {
  if (is_special_file(path))
    write(path);
  else
    write_file_atomically(path, write);
}

std::string last_system_error() {
  const int number = errno;
  return number != 0 ? std::strerror(number) : "unknown reason";
}

void remove_stale_temporaries(const std::string& path, const std::vector<std::string>& keep) {
  const fs::path target(path);
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string prefix = target.filename().string() + ".tmp-";
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    // "<pid>-<hex>": the writer's process id decides whether the file is still being written.
    const std::string rest = name.substr(prefix.size());
    const auto dash = rest.find('-');
    if (dash == std::string::npos || dash == 0) continue;
    long pid = 0;
    const auto [end_of_pid, status] = std::from_chars(rest.data(), rest.data() + dash, pid);
    if (status != std::errc() || end_of_pid != rest.data() + dash || pid <= 0) continue;
    if (pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    if (std::any_of(keep.begin(), keep.end(), [&](const std::string& kept) {
          return fs::equivalent(it->path(), kept, ignored);
        }))
      continue;
    fs::remove(it->path(), ignored);
  }
}

void refuse_to_overwrite_inputs(const std::string& path, const std::vector<std::string>& inputs) {
  std::error_code error;
  const fs::path target = fs::weakly_canonical(path, error);
  if (error) throw Error(path + ": cannot resolve the output path: " + error.message());
  for (const auto& input : inputs) {
    const fs::path source = fs::weakly_canonical(input, error);
    if (!error && source == target)
      throw Error(path + ": refusing to write: it is the input file '" + input +
                  "' (choose another output path)");
  }
}

}  // namespace anisogran
