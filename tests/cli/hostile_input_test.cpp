// hostile inputs at every entry point (issue 7): each row is a command, the one error line it
// must print, and no output left behind; README's "Hostile inputs" table lists the same rows
// (checked below), so the documentation cannot drift from what the program says
#include <fstream>

#include "cli_fixture.hpp"

using namespace cli_test;

namespace {

struct Hostile {
  const char* what;     // the README row
  std::string args;     // run in the test directory (the fixture files below are there)
  std::string message;  // the whole stderr line, without "error: " and the newline
};

// 10⁵ × 10⁵ cells, 40 movers on a 1000 × 1000 grid, and other files a user may write by hand
void write_fixtures(const fs::path& dir) {
  write_file(dir / "w.json", read_file(world("case-1a")));
  write_file(dir / "huge-grid.json", R"({"name": "huge", "size": 100000})");
  std::string movers = R"({"name": "movers", "size": 1000, "moving_obstacles": [)";
  for (int i = 1; i <= 40; ++i)
    movers += (i > 1 ? ", " : "") + std::string(R"({"start": [)") + std::to_string(i) + R"(, 5], "region": {"min": [)" +
              std::to_string(i) + R"(, 5], "max": [)" + std::to_string(i) + ", 6]}}";
  write_file(dir / "movers.json", movers + "]}");
  write_file(dir / "text-cell.json", R"({"name": "x", "size": 10, "obstacles": [[3, "a"]]})");
  write_file(dir / "cut.json", R"({"name": "x", "size": 10)");
  write_file(dir / "overflow.json", R"({"name": "x", "size": 1e400})");
  write_file(dir / "runs.json", R"({"runs": 1000000000})");
  write_file(dir / "alpha.json", R"({"alpha": "fast"})");
  write_file(dir / "robot-neg.json", R"({"name": "r", "wheel": {"radius": -1}})");
  write_file(dir / "robot-big.json", R"({"name": "r", "chassis": {"mass": 1e400}})");
  write_file(dir / "sweep.json", R"({"name": "s", "worlds": ["w.json"], "agents": [1], "algorithms": {"1": ["dqn"]}})");
  write_file(dir / "a-file", "");
}

const std::string W = "--world w.json --quiet";

std::vector<Hostile> rows() {
  return {
      {"a 100000 × 100000 grid", "run --world huge-grid.json", "huge-grid.json: size: must be at most 1000 (got 100000)"},
      {"40 moving obstacles on a 1000 × 1000 grid", "run --world movers.json",
       "movers.json: moving_obstacles: 40 moving obstacles on 1000x1000 cells exceed the limit of 33554432 (moving obstacles × size²)"},
      {"a cell that is not a number", "run --world text-cell.json", "text-cell.json: obstacles[0][1]: expected an integer, got a string"},
      {"a truncated file", "run --world cut.json",
       "cut.json: line 1, column 25: not valid JSON (truncated?): syntax error while parsing object - unexpected end of input; expected '}'"},
      {"a number beyond double", "run --world overflow.json", "overflow.json: not valid JSON: number overflow parsing '1e400'"},
      {"a missing world file", "run --world nothere.json", "nothere.json: cannot open the file"},
      {"10⁹ runs in a spec", "run " + W + " --spec runs.json", "runs.json: runs: must be an integer in [1, 100000] (got 1000000000)"},
      {"a rate given as text in a spec", "run " + W + " --spec alpha.json", "alpha.json: alpha: expected a number, got a string"},
      {"an unknown algorithm in a sweep", "sweep sweep.json", "sweep.json: algorithms.1[0]: unknown algorithm 'dqn' (known: q, sarsa, phe-q, phe-sarsa, q-swarm, sarsa-swarm, "
       "phe-q-swarm, phe-sarsa-swarm, ffq, foe-q, all)"},
      {"a negative wheel radius", "run " + W + " --env physics --robot robot-neg.json",
       "robot-neg.json: wheel.radius: must be a finite number in (0, 1000] (got -1.000000)"},
      {"a robot mass beyond double", "run " + W + " --env physics --robot robot-big.json",
       "robot-big.json: not valid JSON: number overflow parsing '1e400'"},
      {"10⁹ runs", "run " + W + " --runs 1000000000", "--runs: runs: must be an integer in [1, 100000] (got 1000000000)"},
      {"zero runs", "run " + W + " --runs 0", "--runs: runs: must be an integer in [1, 100000] (got 0)"},
      {"non-numeric runs", "run " + W + " --runs abc", "--runs: runs: expected an integer, got 'abc'"},
      {"negative attempts", "run " + W + " --attempts -5", "--attempts: attempts: must be an integer in [1, 10000000] (got -5)"},
      {"a step cap in scientific notation", "run " + W + " --max-steps 1e12", "--max-steps: max_steps: expected an integer, got '1e12'"},
      {"huge thread count", "run " + W + " --threads 99999", "--threads: Value 99999 not in range 0 to 1024 (see swarmnav --help)"},
      {"1000 agents", "run " + W + " --agents 1000", "--agents: agents: must be an integer in [1, 64] (got 1000)"},
      {"a negative seed", "run " + W + " --seed -1", "--seed: seed: expected an integer, got '-1'"},
      {"runs × attempts too many to log", "run " + W + " --runs 100000 --attempts 10000",
       "--runs: runs: runs × attempts × (agents + 1) = 2000000000 exceeds the limit 268435456 of logged attempt lengths"},
      {"a NaN rate", "run " + W + " --set alpha=nan", "--set: alpha: must be a finite number in [0, 1] (got nan)"},
      {"an infinite rate", "run " + W + " --set alpha=inf", "--set: alpha: must be a finite number in [0, 1] (got inf)"},
      {"a negative rate", "run " + W + " --set epsilon=-0.1", "--set: epsilon: must be a finite number in [0, 1] (got -0.1)"},
      {"gamma of 1.5", "run " + W + " --set gamma=1.5", "--set: gamma: must be a finite number in [0, 1) (got 1.5)"},
      {"an evaporation rate of 2", "run " + W + " --set phe_evaporation=2",
       "--set: phe_evaporation: must be a finite number in [0, 1] (got 2)"},
      {"an unknown algorithm", "run " + W + " --algo dqn",
       "--algo: algo: unknown algorithm 'dqn' (known: q, sarsa, phe-q, phe-sarsa, q-swarm, sarsa-swarm, phe-q-swarm, "
       "phe-sarsa-swarm, ffq, foe-q, all)"},
      {"an unknown env", "run " + W + " --env gym", "--env: env: expected grid | physics | model, got 'gym'"},
      {"an --out that is a file", "run " + W + " --out a-file", "--out: 'a-file' exists and is not a directory"},
      {"an --out that cannot be made", "run " + W + " --out /proc/swarmnav-out",
       "--out: cannot create '/proc/swarmnav-out': No such file or directory"},
      {"zero rollouts", "validate --world w.json --rollouts 0", "--rollouts: Value 0 not in range 1 to 10000 (see swarmnav --help)"},
  };
}

// README's text with markdown's escaped pipes read back as pipes
std::string readme() {
  std::string text = read_file(fs::path(SWARMNAV_WORLDS_DIR).parent_path() / "README.md");
  for (std::size_t p = 0; (p = text.find("\\|", p)) != std::string::npos;) text.erase(p, 1);
  return text;
}

}  // namespace

TEST_F(Cli, HostileInputsGetOneErrorLineAndLeaveNothing) {
  write_fixtures(dir_);
  const auto before = [&] {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::recursive_directory_iterator(dir_)) ++n;
    return n;
  }();
  for (const Hostile& h : rows()) {
    SCOPED_TRACE(h.what);
    const Outcome o = run(h.args);
    EXPECT_EQ(o.status, 2) << h.args;
    EXPECT_EQ(o.out, "") << h.args;
    EXPECT_EQ(o.err, "error: " + h.message + "\n") << h.args;
  }
  // nothing was written: no results folder, no temporary file
  std::size_t after = 0;
  for ([[maybe_unused]] const auto& e : fs::recursive_directory_iterator(dir_)) ++after;
  EXPECT_EQ(after, before);
  EXPECT_FALSE(fs::exists(dir_ / "results"));
}

TEST(HostileInputTable, EveryRowIsInTheReadme) {
  const std::string text = readme();
  for (const Hostile& h : rows()) {
    EXPECT_NE(text.find(std::string("| ") + h.what + " |"), std::string::npos) << "README lacks the row: " << h.what;
    EXPECT_NE(text.find(h.message), std::string::npos) << "README lacks the message: " << h.message;
  }
}

TEST_F(Cli, DivergingSwarmWeightsStopTheRunWithANumericalError) {
  // valid parameters whose dynamics are not: W = 10 makes the swarm velocities overflow
  write_fixtures(dir_);
  const Outcome o = run("run --world w.json --algo q-swarm --agents 2 --runs 1 --attempts 2500 --quiet --out r"
                        " --set swarm_w=10 --set swarm_c1=100 --set swarm_c2=100 --set swarm_every=1");
  EXPECT_EQ(o.status, 3);
  EXPECT_THAT(o.err, StartsWith("error: numerical error: swarm exchange "));
  EXPECT_THAT(o.err, HasSubstr("swarm_w, swarm_c1 and swarm_c2 let the velocities diverge"));
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_TRUE(!fs::exists(dir_ / "r") || fs::is_empty(dir_ / "r"));
}
