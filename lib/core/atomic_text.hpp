// Text outputs (YAML, Markdown, CSV) written through write_file_atomically.
#pragma once

#include <string>

namespace anisogran {

// Writes text to path atomically (or through a FIFO or device: write_text_output); Error naming
// the path and the system's reason on failure.
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace anisogran
