#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>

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

// The temporary being written, for the signal handler: a kill during the write (SIGINT, SIGTERM,
// SIGHUP) removes it before the process dies of the signal, so no "<path>.tmp-..." stays behind.
// One slot: the tools write one file at a time, from one thread.
char g_temporary[4096];
volatile std::sig_atomic_t g_writing = 0;

extern "C" void remove_temporary_and_reraise(int signal_number) {
  if (g_writing) ::unlink(g_temporary);  // async-signal-safe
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
      action.sa_handler = remove_temporary_and_reraise;
      sigemptyset(&action.sa_mask);
      ::sigaction(signal_number, &action, nullptr);
    }
    return true;
  }();
  (void)installed;
}

// Registers the temporary for the handler while it exists (from before its creation until it is
// renamed or removed).
class TemporaryGuard {
 public:
  explicit TemporaryGuard(const std::string& temporary) {
    install_signal_handlers_once();
    if (temporary.size() >= sizeof g_temporary) return;  // too long to register: not guarded
    temporary.copy(g_temporary, temporary.size());
    g_temporary[temporary.size()] = '\0';
    std::atomic_signal_fence(std::memory_order_seq_cst);
    g_writing = 1;
  }
  ~TemporaryGuard() {
    g_writing = 0;
    std::atomic_signal_fence(std::memory_order_seq_cst);
  }
  TemporaryGuard(const TemporaryGuard&) = delete;
  TemporaryGuard& operator=(const TemporaryGuard&) = delete;
};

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
  const TemporaryGuard guard(temporary);
  try {
    write(temporary);
    flush_to_disk(temporary);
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
  // The rename itself is durable once the folder's entry is on disk. A failure
  // here leaves a complete file in place, so it is not reported.
  const int descriptor = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (descriptor >= 0) {
    ::fsync(descriptor);
    ::close(descriptor);
  }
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
