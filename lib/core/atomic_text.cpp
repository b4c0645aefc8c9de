#include "core/atomic_text.hpp"

#include <fstream>

#include "core/atomic_file.hpp"
#include "core/types.hpp"

namespace anisogran {

void write_text_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw Error("cannot write '" + path + "' (via '" + temporary + "')");
  });
}

}  // namespace anisogran
