#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>


using namespace swarmnav;
namespace fs = std::filesystem;

namespace {
class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "swarmnav-atomic-XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  void put(const fs::path& p, const std::string& text) const { std::ofstream(p) << text; }
  std::string read(const fs::path& p) const {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  std::set<std::string> names(const fs::path& d) const {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(d)) out.insert(e.path().filename().string());
    return out;
  }
  fs::path dir_;
};
}  // namespace

TEST_F(AtomicFile, WritesEveryFileWholeAndLeavesNoTemporary) {
  write_files_atomic({{(dir_ / "a.csv").string(), "1,2\n"}, {(dir_ / "b.json").string(), "{}\n"}});
  EXPECT_EQ(read(dir_ / "a.csv"), "1,2\n");
  EXPECT_EQ(read(dir_ / "b.json"), "{}\n");
  EXPECT_EQ(names(dir_), (std::set<std::string>{"a.csv", "b.json"}));
  // a directory where a file should go: refused before anything is renamed
  fs::create_directories(dir_ / "c.csv");
  EXPECT_THROW(write_files_atomic({{(dir_ / "a.csv").string(), "new\n"}, {(dir_ / "c.csv").string(), "x"}}), std::runtime_error);
  EXPECT_EQ(read(dir_ / "a.csv"), "1,2\n");
  EXPECT_EQ(names(dir_), (std::set<std::string>{"a.csv", "b.json", "c.csv"}));
}

TEST_F(AtomicFile, TemporariesAreHiddenAndNamedSoThatNoUserFileIsTakenForOne) {
  write_file_atomic((dir_ / "a.csv").string(), "x");
  EXPECT_EQ(names(dir_), (std::set<std::string>{"a.csv"}));
  // the exact shape: prefix, a name, '-', six letters or digits
  EXPECT_TRUE(is_temporary_name(".swarmnav-tmp-a.csv-Ab12Cd"));
  EXPECT_TRUE(is_temporary_name(".swarmnav-tmp-x-ZZZZZZ"));
  for (const char* user : {"notes.tmp-XYZ123", "a.csv.tmp-Ab12Cd", ".swarmnav-tmp-a.csv-Ab12C", ".swarmnav-tmp-a.csv_Ab12Cd",
                           ".swarmnav-tmp-a-Ab12C!", "swarmnav-tmp-a-Ab12Cd", ".swarmnav-tmp--abc"})
    EXPECT_FALSE(is_temporary_name(user)) << user;
}
