// Atomic file output, shared by every writer (states, series, CSV, ...): a reader
// never sees a half-written file, and a failed write leaves nothing behind.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace anisogran {

// Calls write(temporary_path) to fill "<path>.tmp-<pid>-<random>" in the same
// folder (so that the final rename stays on one file system), flushes it to disk
// and renames it over path. write must have closed the file when it returns. If
// write throws, or flushing or renaming fails, the temporary is removed and an
// Error (or write's exception) propagates; path is then left untouched. A SIGINT, SIGTERM or
// SIGHUP during the write removes the temporary before the process ends by that signal (a
// handler is installed on the first write, for signals whose disposition is the default).
// A path that is a symbolic link is written at the file it names, and the link stays; a path
// that exists and is not a regular file (a device such as /dev/full, a FIFO, a socket) is an
// Error: renaming over it would replace the device by a regular file.
void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& temporary_path)>& write);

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
