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
void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& temporary_path)>& write);

// Removes the temporaries "<path>.tmp-<pid>-<hex>" that a writer killed before it could clean up
// (SIGKILL, a power cut) left beside path: those whose process no longer exists.
void remove_stale_temporaries(const std::string& path);

// Throws Error if path names the same file as any of inputs (compared after
// std::filesystem::weakly_canonical): a tool never overwrites its own input.
void refuse_to_overwrite_inputs(const std::string& path, const std::vector<std::string>& inputs);

}  // namespace anisogran
