// Atomic file output, shared by every writer (states, series, CSV, ...): a reader
// never sees a half-written file, and a failed write leaves nothing behind.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace anisogran {

// Calls write(temporary_path) to fill "<path>.tmp-<pid>-<random>" in the same
// folder (so that the final rename stays on one file system), flushes it to disk
// and renames it over path (or, while an OutputGroup is open, leaves the rename to the group's
// commit()). write must have closed the file when it returns. If
// write throws, or flushing or renaming fails, the temporary is removed and an
// Error (or write's exception) propagates; path is then left untouched. A SIGINT, SIGTERM or
// SIGHUP during the write removes the temporary before the process ends by that signal (a
// handler is installed on the first write, for signals whose disposition is the default).
// A path that is a symbolic link is written at the file it names, and the link stays; a path
// that exists and is not a regular file (a device such as /dev/full, a FIFO, a socket) is an
// Error: renaming over it would replace the device by a regular file.
// The most characters the temporary's name adds to the file's: ".tmp-", a process id of up to 10
// digits, "-", 16 hex digits.
inline constexpr std::size_t kTemporarySuffixLength = 32;

void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& temporary_path)>& write);

// A run's outputs, all or nothing: while a group is open, write_file_atomically writes and flushes
// each file's temporary but defers its rename; commit() renames them all, in the order they were
// written, and if one rename fails removes those it renamed before. A group that ends without
// commit() removes the temporaries it holds; discard() also removes the files written at once
// (WriteAtOnce) for it. So a failure late in a run (a full disk under its last output) leaves
// none of the run's outputs, only its inputs. run_tool_main (app/cli.hpp) opens one around a
// tool's work; one group at a time, used from one thread. Outputs written through (a FIFO, a
// device: write_text_output) cannot be held back and are not part of the group.
class OutputGroup {
 public:
  OutputGroup();
  ~OutputGroup();
  OutputGroup(const OutputGroup&) = delete;
  OutputGroup& operator=(const OutputGroup&) = delete;
  // Renames every deferred temporary over its path, then runs the after_commit actions; throws
  // Error (after removing what it renamed and the temporaries left) if a rename fails.
  void commit();
  // The run failed: removes the deferred temporaries and the files written at once for removal.
  void discard();
};

// Within its scope, write_file_atomically renames at once even while an OutputGroup is open: for
// files that must be on disk before the run ends. A snapshot, which a checkpoint names and a
// resume needs, is removed by discard() (OnFailure::remove); the checkpoint itself, which exists
// to be resumed from after a failure, is kept (OnFailure::keep).
class WriteAtOnce {
 public:
  enum class OnFailure { remove, keep };
  explicit WriteAtOnce(OnFailure on_failure);
  ~WriteAtOnce();
  WriteAtOnce(const WriteAtOnce&) = delete;
  WriteAtOnce& operator=(const WriteAtOnce&) = delete;

 private:
  int previous_;
};

// Runs action once the open group's outputs are committed (at once if no group is open), e.g. a
// checkpoint's removal, which must wait until the run's outputs are on disk.
void after_commit(std::function<void()> action);

// The file that holds what this run last wrote to path: its temporary while an open group
// defers the rename, else path itself; for a writer that reads an output back (an XDMF sidecar
// describes the state file it sits beside).
std::string written_content(const std::string& path);

// The file that writing path creates or replaces: path itself, or for a symbolic link the file
// it names (through every link, also when that file does not exist yet), so that the link stays.
std::string written_path(const std::string& path);

// For text outputs (CSV, YAML, Markdown): write_file_atomically, except that a path that exists
// and is not a regular file (a FIFO, /dev/stdout, /dev/null) is written through: write(path)
// fills it directly, with no temporary, no rename and no flush (a stream cannot be all or
// nothing).
void write_text_output(const std::string& path,
                       const std::function<void(const std::string& target_path)>& write);

// The system's reason for the last failed call (strerror(errno), e.g. "No space left on
// device"), for the messages of writers whose streams do not report one.
std::string last_system_error();

// Removes the temporaries "<path>.tmp-<pid>-<hex>" that a writer killed before it could clean up
// (SIGKILL, a power cut) left beside path: those whose process no longer exists, except any that
// is one of `keep` (a run's inputs: an input is never removed, whatever its name).
void remove_stale_temporaries(const std::string& path, const std::vector<std::string>& keep = {});

// Throws Error if path names the same file as any of inputs (compared after
// std::filesystem::weakly_canonical): a tool never overwrites its own input.
void refuse_to_overwrite_inputs(const std::string& path, const std::vector<std::string>& inputs);

}  // namespace anisogran
