// SHA-256 against the FIPS 180-4 / NIST example vectors, and the provenance record.
#include <gtest/gtest.h>

#include <ctime>
#include <fstream>
#include <regex>

#include "core/provenance.hpp"
#include "support/test_support.hpp"

namespace anisogran {
namespace {

TEST(Sha256, FipsExampleVectors) {
  EXPECT_EQ(sha256_bytes("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_bytes(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_bytes("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_bytes("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnop"
                         "jklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  EXPECT_EQ(sha256_bytes(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Messages whose padding ends exactly at, or spills past, a 64-byte block.
TEST(Sha256, PaddingBoundaries) {
  EXPECT_EQ(sha256_bytes(std::string(55, 'a')),
            "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(sha256_bytes(std::string(56, 'a')),
            "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  EXPECT_EQ(sha256_bytes(std::string(63, 'a')),
            "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34");
  EXPECT_EQ(sha256_bytes(std::string(64, 'a')),
            "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
  EXPECT_EQ(sha256_bytes(std::string(65, 'a')),
            "635361c48bb9eab14198e76ea8ab7f1a41685d6ad62aa9146d301d4f17eb0ae0");
  EXPECT_EQ(sha256_bytes(std::string(119, 'a')),
            "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb");
  EXPECT_EQ(sha256_bytes(std::string(120, 'a')),
            "2f3d335432c70b580af0e8e1b3674a7c020d683aa5f73aaaedfdc55af904c21c");
}

// Every byte value, and more than one 64 KiB read chunk.
TEST(Sha256, FileEqualsBytesOfItsContent) {
  testing::ScratchDir dir;
  std::string content;
  for (int i = 0; i < 200001; ++i) content += static_cast<char>((i * 7919) % 256);
  std::ofstream(dir.file("data.bin"), std::ios::binary) << content;
  EXPECT_EQ(sha256_file(dir.file("data.bin")), sha256_bytes(content));
  std::ofstream(dir.file("empty.bin"), std::ios::binary).close();
  EXPECT_EQ(sha256_file(dir.file("empty.bin")), sha256_bytes(""));
}

TEST(Sha256, MissingFileIsAnError) {
  testing::ScratchDir dir;
  try {
    sha256_file(dir.file("absent.h5"));
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("absent.h5"), std::string::npos) << e.what();
  }
}

TEST(Provenance, UtcTimeIsIso8601AndNow) {
  const std::string now = utc_now_iso8601();
  ASSERT_TRUE(std::regex_match(now, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)"))) << now;
  std::tm parsed{};
  ASSERT_NE(strptime(now.c_str(), "%Y-%m-%dT%H:%M:%SZ", &parsed), nullptr);
  const double difference = std::difftime(timegm(&parsed), std::time(nullptr));
  EXPECT_LE(std::abs(difference), 60.0) << now;
}

TEST(Provenance, RecordsToolCommandLineAndInputHashes) {
  testing::ScratchDir dir;
  const std::string input = dir.file("in.h5");
  std::ofstream(input, std::ios::binary) << "some bytes";
  const char* argv[] = {"compress", "--in", input.c_str(), "--note", "two words"};
  const Provenance provenance = make_provenance("compress", 5, argv, {input});
  EXPECT_EQ(provenance.tool, "compress");
  EXPECT_EQ(provenance.tool_version, kVersion);
  EXPECT_EQ(provenance.command_line, "compress --in " + input + " --note 'two words'");
  ASSERT_EQ(provenance.parent_sha256.size(), 1u);
  EXPECT_EQ(provenance.parent_sha256.at(input), sha256_bytes("some bytes"));
  EXPECT_TRUE(std::regex_match(provenance.created, std::regex(R"(\d{4}-.*Z)")));
}

TEST(Provenance, MissingInputIsAnError) {
  testing::ScratchDir dir;
  const char* argv[] = {"relax"};
  EXPECT_THROW(make_provenance("relax", 1, argv, {dir.file("absent.h5")}), Error);
}

}  // namespace
}  // namespace anisogran
