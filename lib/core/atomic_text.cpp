#include "core/atomic_text.hpp"

#include <cerrno>
#include <fstream>

#include "core/atomic_file.hpp"
#include "core/types.hpp"

namespace anisogran {

void write_text_atomically(const std::string& path, const std::string& text) {
  write_text_output(path, [&](const std::string& target) {
    errno = 0;
    std::ofstream out(target, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw Error(path + ": cannot write: " + last_system_error());
  });
}

}  // namespace anisogran
