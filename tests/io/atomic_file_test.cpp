#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "io/input_error.hpp"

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

TEST_F(AtomicFile, PreparingAFolderRemovesTheTemporariesOfAKilledWriter) {
  // what SIGKILL between staging and rename leaves, beside files that only look alike
  for (const char* name : {"a.csv.tmp-Ab12Cd", "sweep.json.tmp-ZZZZZZ", "a.csv", "notes.tmp-abc", "x.tmp-ABCDEFG",
                           ".tmp-abcdef", "y.tmp-ab_cde"})
    put(dir_ / name, "text");
  fs::create_directories(dir_ / "sub");
  put(dir_ / "sub" / "b.csv.tmp-Qw34Er", "deeper: another folder's writer");
  prepare_output_dir(dir_.string(), "--out", {"a.csv"});
  EXPECT_EQ(names(dir_), (std::set<std::string>{"a.csv", "notes.tmp-abc", "x.tmp-ABCDEFG", ".tmp-abcdef", "y.tmp-ab_cde", "sub"}));
  EXPECT_EQ(names(dir_ / "sub"), (std::set<std::string>{"b.csv.tmp-Qw34Er"}));
  EXPECT_EQ(read(dir_ / "a.csv"), "text");
}

TEST_F(AtomicFile, PreparingRefusesAFileWhereTheFolderOrAnOutputGoes) {
  put(dir_ / "plain", "x");
  EXPECT_THROW(prepare_output_dir((dir_ / "plain").string(), "--out"), InputError);
  fs::create_directories(dir_ / "out" / "summary.json");
  EXPECT_THROW(prepare_output_dir((dir_ / "out").string(), "--out", {"summary.json"}), InputError);
  prepare_output_dir((dir_ / "new" / "deep").string(), "--out");
  EXPECT_TRUE(fs::is_directory(dir_ / "new" / "deep"));
}
