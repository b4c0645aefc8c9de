// write_file_atomically when the process is killed during the write: the temporary is removed
// before the process dies of the signal (docs/errors.md, row F2).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.hpp"
#include "support/test_support.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;

// The child writes the temporary, then receives the signal while it is still open for writing.
void expect_no_temporary_after(int signal_number) {
  ScratchDir dir;
  const std::string path = dir.file("out.txt");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    write_file_atomically(path, [&](const std::string& temporary) {
      std::ofstream(temporary) << "half of a file";
      std::raise(signal_number);  // delivered before raise returns
    });
    ::_exit(0);  // not reached: the signal ends the child
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status)) << "the child should die of the signal, status " << status;
  if (WIFSIGNALED(status)) {
    EXPECT_EQ(WTERMSIG(status), signal_number);
  }
  EXPECT_TRUE(fs::is_empty(dir.path())) << "a temporary or the output was left behind";
}

TEST(AtomicFileSignals, SigtermDuringTheWriteLeavesNoTemporary) {
  expect_no_temporary_after(SIGTERM);
}

TEST(AtomicFileSignals, SigintDuringTheWriteLeavesNoTemporary) {
  expect_no_temporary_after(SIGINT);
}

TEST(AtomicFileSignals, AWriteAfterAnotherStillCompletes) {
  ScratchDir dir;
  for (const char* text : {"one", "two"})
    write_file_atomically(dir.file("x.txt"),
                          [&](const std::string& temporary) { std::ofstream(temporary) << text; });
  std::ifstream in(dir.file("x.txt"));
  std::string text;
  in >> text;
  EXPECT_EQ(text, "two");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace anisogran::testing
