// write_new_file: the mode is the file's from its creation, and nothing is overwritten.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "key_material_fixture.hpp"
#include "security/new_file.hpp"
#include "security/security_error.hpp"

namespace covernet::security {
namespace {

using testing::KeyMaterialTest;
namespace fs = std::filesystem;

TEST_F(KeyMaterialTest, APrivateFileIsOwnerOnlyEvenUnderAPermissiveUmask) {
  const mode_t old = ::umask(0);
  write_new_file(scratch_ / "key", "secret\n", FileAccess::owner_only);
  write_new_file(scratch_ / "cert", "public\n", FileAccess::world_readable);
  ::umask(old);
  struct stat st {};
  ASSERT_EQ(::stat((scratch_ / "key").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  ASSERT_EQ(::stat((scratch_ / "cert").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0644u);
  std::ifstream in(scratch_ / "key");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "secret");
}

TEST_F(KeyMaterialTest, AnExistingFileIsNeverOverwritten) {
  std::ofstream(scratch_ / "key") << "old\n";
  try {
    write_new_file(scratch_ / "key", "new\n", FileAccess::owner_only);
    FAIL() << "overwrote the file";
  } catch (const SecurityError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("key exists already; it is not overwritten"));
  }
  std::ifstream in(scratch_ / "key");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "old");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(scratch_)) ++entries;
  EXPECT_EQ(entries, 1u) << "the temporary file is removed";
}

}  // namespace
}  // namespace covernet::security
