// Text outputs (YAML, Markdown, CSV) written through write_file_atomically.
#pragma once

#include <string>

namespace anisogran {

// Writes text to path atomically; Error naming the path on failure.
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace anisogran
