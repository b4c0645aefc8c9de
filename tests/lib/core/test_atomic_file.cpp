// write_file_atomically when the process is killed during the write: the temporary is removed
// before the process dies of the signal (docs/errors.md, row F2); an OutputGroup's outputs, all
// or nothing (row F5).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/types.hpp"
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

void write_text(const std::string& path, const std::string& text) {
  write_file_atomically(path,
                        [&](const std::string& temporary) { std::ofstream(temporary) << text; });
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  return text;
}

std::vector<std::string> names_in(const ScratchDir& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir.path()))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OutputGroup, OutputsAppearOnlyAtCommit) {
  ScratchDir dir;
  write_text(dir.file("b.txt"), "old");
  OutputGroup group;
  write_text(dir.file("a.txt"), "new a");
  write_text(dir.file("b.txt"), "new b");
  write_text(dir.file("a.txt"), "newer a");  // written again: one temporary, the last text
  EXPECT_FALSE(fs::exists(dir.file("a.txt")));
  EXPECT_EQ(text_of(dir.file("b.txt")), "old");
  // What the run wrote can be read back from its temporary meanwhile.
  EXPECT_NE(written_content(dir.file("a.txt")), dir.file("a.txt"));
  EXPECT_EQ(text_of(written_content(dir.file("a.txt"))), "newer a");
  EXPECT_EQ(names_in(dir).size(), 3u);  // b.txt and two temporaries
  bool after = false;
  after_commit([&] { after = true; });
  EXPECT_FALSE(after);
  group.commit();
  EXPECT_TRUE(after);
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a.txt", "b.txt"}));
  EXPECT_EQ(text_of(dir.file("a.txt")), "newer a");
  EXPECT_EQ(text_of(dir.file("b.txt")), "new b");
  EXPECT_EQ(written_content(dir.file("a.txt")), dir.file("a.txt"));
}

TEST(OutputGroup, AGroupEndedWithoutCommitLeavesNothing) {
  ScratchDir dir;
  write_text(dir.file("kept.txt"), "old");
  bool after = false;
  {
    OutputGroup group;
    write_text(dir.file("a.txt"), "a");
    write_text(dir.file("kept.txt"), "new");
    after_commit([&] { after = true; });
  }
  EXPECT_FALSE(after);
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"kept.txt"});
  EXPECT_EQ(text_of(dir.file("kept.txt")), "old");
}

TEST(OutputGroup, FilesWrittenAtOnceAreRemovedOnFailureUnlessKept) {
  ScratchDir dir;
  {
    OutputGroup group;
    {
      const WriteAtOnce at_once(WriteAtOnce::OnFailure::remove);
      write_text(dir.file("snapshot.txt"), "s");
    }
    {
      const WriteAtOnce at_once(WriteAtOnce::OnFailure::keep);
      write_text(dir.file("checkpoint.txt"), "c");
    }
    EXPECT_TRUE(fs::exists(dir.file("snapshot.txt")));  // on disk at once
    EXPECT_TRUE(fs::exists(dir.file("checkpoint.txt")));
    write_text(dir.file("out.txt"), "o");
    group.discard();
  }
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"checkpoint.txt"});
  {
    // Interrupted (no discard): what was written at once stays for a resume.
    OutputGroup group;
    const WriteAtOnce at_once(WriteAtOnce::OnFailure::remove);
    write_text(dir.file("snapshot.txt"), "s");
  }
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"checkpoint.txt", "snapshot.txt"}));
}

TEST(OutputGroup, AFailedRenameUndoesTheCommit) {
  ScratchDir dir;
  OutputGroup group;
  write_text(dir.file("a.txt"), "a");
  write_text(dir.file("b.txt"), "b");
  // b.txt becomes a non-empty folder before the commit: its rename fails after a.txt's.
  fs::create_directories(dir.file("b.txt/inside"));
  EXPECT_THROW(group.commit(), Error);
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"b.txt"});  // a.txt removed, no temporary
}

TEST(OutputGroupSignals, SigtermBeforeTheCommitLeavesNoTemporary) {
  ScratchDir dir;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    OutputGroup group;
    write_text(dir.file("a.txt"), "a");
    write_text(dir.file("b.txt"), "b");
    std::raise(SIGTERM);
    ::_exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_TRUE(fs::is_empty(dir.path())) << "a temporary was left behind";
}

}  // namespace
}  // namespace anisogran::testing
