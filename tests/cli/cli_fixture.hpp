// the fixture of the CLI tests: the swarmnav binary run in a fresh directory, its exit status
// and output captured
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace cli_test {

struct Outcome {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// single quotes keep the shell from touching the path
inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string world(const std::string& name) { return std::string(SWARMNAV_WORLDS_DIR) + "/" + name + ".json"; }

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(line);
  while (std::getline(in, part, sep)) parts.push_back(part);
  return parts;
}

// the small sweep of the sweep tests: three worlds (a moving goal among them) x {1, 2}
// agents x 2 algorithms = 12 jobs of `runs` runs
inline std::string small_sweep_spec(int runs) {
  return R"({
      "name": "small",
      "worlds": [")" +
         world("case-1a") + R"(", ")" + world("case-2a") + R"(", ")" + world("case-3a") + R"("],
      "agents": [1, 2],
      "algorithms": {"1": ["q", "phe-q"], "2": ["sarsa", "q-swarm"]},
      "parameters": {"runs": )" +
         std::to_string(runs) + R"(, "attempts": 150, "max_steps": 400, "seed": 3}
    })";
}

// every file of a sweep directory but the timing files, by relative path
inline std::map<std::string, std::string> result_bytes(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "timing.json") continue;
    out[fs::relative(e.path(), dir).string()] = read_file(e.path());
  }
  return out;
}

// two such listings equal, or the paths that tell them apart (not megabytes of contents)
using ResultBytes = std::map<std::string, std::string>;
inline ::testing::AssertionResult same_bytes(const ResultBytes& got, const ResultBytes& want) {
  std::string diff;
  for (const auto& [path, bytes] : got)
    if (!want.count(path))
      diff += " extra " + path + ";";
    else if (want.at(path) != bytes)
      diff += " differs " + path + ";";
  for (const auto& [path, bytes] : want)
    if (!got.count(path)) diff += " missing " + path + ";";
  if (diff.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "results not the same:" << diff;
}

// every test gets a fresh directory under /tmp, and the binary runs with it as cwd
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* bin = std::getenv("SWARMNAV_BIN");
    ASSERT_NE(bin, nullptr) << "SWARMNAV_BIN must hold the path of the swarmnav binary";
    bin_ = bin;
    ASSERT_TRUE(fs::exists(bin_)) << bin_;
    std::string tmpl = "/tmp/swarmnav-cli-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  Outcome run(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd = "cd " + quoted(dir_.string()) + " && " + quoted(bin_) + " " + args + " >" +
                            quoted(out.string()) + " 2>" + quoted(err.string()) + " </dev/null";
    const int raw = std::system(cmd.c_str());
    Outcome o;
    o.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    o.out = read_file(out);
    o.err = read_file(err);
    fs::remove(out);
    fs::remove(err);
    return o;
  }

  // a refusal: status 2 and exactly `message` as its one error line
  void expect_refused(const std::string& args, const std::string& message) const {
    const Outcome o = run(args);
    EXPECT_EQ(o.status, 2) << args;
    EXPECT_EQ(o.err, "error: " + message + "\n") << args;
  }

  // bad input: status 2, nothing on stdout, one "error: " line naming each of `names`, and
  // the --out directory never made
  void expect_bad_input(const std::string& args, const std::vector<std::string>& names) const {
    SCOPED_TRACE(args);
    const fs::path out = dir_ / "out";
    const Outcome o = run(args + " --out " + quoted(out.string()));
    EXPECT_EQ(o.status, 2);
    EXPECT_EQ(o.out, "");
    EXPECT_THAT(o.err, StartsWith("error: "));
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_TRUE(!o.err.empty() && o.err.back() == '\n') << o.err;
    for (const std::string& name : names) EXPECT_THAT(o.err, HasSubstr(name));
    EXPECT_FALSE(fs::exists(out)) << "bad input created " << out;
  }

  // `swarmnav <command> SPEC --threads 2 --out OUT` killed with `signal` after `seconds`; its exit
  // status (its stderr in killed.err)
  int killed(const std::string& command, const fs::path& spec_file, const fs::path& out, const char* signal,
             double seconds) const {
    const std::string cmd = "cd " + quoted(dir_.string()) + " && timeout --preserve-status -s " + signal + " " +
                            std::to_string(seconds) + " " + quoted(bin_) + " " + command + " " +
                            quoted(spec_file.string()) + " --threads 2 --out " + quoted(out.string()) +
                            " >/dev/null 2>" + quoted((dir_ / "killed.err").string());
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }

  fs::path put(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    write_file(p, text);
    return p;
  }

  std::string bin_;
  fs::path dir_;
};

}  // namespace cli_test
