#include "common/sha256.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace kitchensim {
namespace {

TEST(Sha256Test, FipsExampleMessages) {
  // FIPS 180-4's examples (NIST's SHA256.pdf): one block, two blocks, a million 'a'
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256Test, AFilesHashIsWhatSha256sumPrints) {
  const auto path = std::filesystem::temp_directory_path() / "kitchensim_sha256_test.bin";
  std::string bytes;
  for (int i = 0; i < 3000; ++i) bytes += static_cast<char>((i * 7919) & 0xFF);
  std::ofstream(path, std::ios::binary) << bytes;
  FILE* pipe = ::popen(("sha256sum " + path.string()).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char line[128] = {};
  ASSERT_NE(std::fgets(line, sizeof(line), pipe), nullptr);
  ::pclose(pipe);
  EXPECT_EQ(Sha256HexOfFile(path), std::string(line, 64));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace kitchensim
