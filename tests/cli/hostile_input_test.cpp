// hostile inputs at every entry point (docs/reliability.md "Hostile inputs"): each row is a command, the one error line
// it must print, and no output left behind; docs/reliability.md's "Hostile inputs" table lists the same rows (checked
// below), so the documentation cannot drift from what the program says
#include <fstream>

#include "cli_fixture.hpp"

using namespace cli_test;

namespace {

struct Hostile {
  const char* what;     // the row of docs/reliability.md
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
  // names that would leave --out, or break the error line
  fs::create_directories(dir / "evil");
  write_file(dir / "evil" / "paths.csv", "algorithm,agent,step,x,y\nx/../../../PWNED,1,0,0,0\n");
  write_file(dir / "dots.json", R"({"name": "..", "worlds": ["w.json"], "agents": [1], "algorithms": {"1": ["q"]}})");
  write_file(dir / "esc.json", R"({"name": "a\u001b[2J", "size": 10})");
  write_file(dir / "bidi.json", "{\"name\": \"\u202egnp.exe\", \"size\": 10}");
  write_file(dir / "nel.json", "{\"name\": \"a\u0085b\", \"size\": 10}");
  fs::create_directories(dir / "foreign");
  write_file(dir / "foreign" / "passwd", "root:x:0:0");
  fs::create_directories(dir / "a-run");
  write_file(dir / "a-run" / ".swarmnav", "swarmnav run\n");
  write_file(dir / "a-run" / "summary.json", "{}");
  fs::create_directories(dir / "a-sweep");
  write_file(dir / "a-sweep" / ".swarmnav", "swarmnav sweep\n");
  // sweeps that look legal
  const std::string sweep_head = R"({"name": "s", "worlds": ["w.json"], )";
  write_file(dir / "ok-sweep.json",
             sweep_head + R"("agents": [1], "algorithms": {"1": ["q"]}, "parameters": {"runs": 1, "attempts": 5}})");
  write_file(dir / "dup-algo.json", sweep_head + R"("agents": [1], "algorithms": {"1": ["q", "q"]}})");
  write_file(dir / "dup-all.json", sweep_head + R"("agents": [2], "algorithms": {"2": ["q,sarsa", "sarsa,q"]}})");
  write_file(dir / "dup-agents.json", sweep_head + R"("agents": [1, 1], "algorithms": {"1": ["q"]}})");
  write_file(
      dir / "dup-vary.json",
      sweep_head + R"("agents": [1], "algorithms": {"1": ["q"]}, "vary": {"alpha": [0.1, 0.10000000000000001]}})");
  write_file(dir / "sweep-agents.json",
             sweep_head + R"("agents": [1], "algorithms": {"1": ["q"]}, "parameters": {"agents": 2}})");
  // physical sense
  write_file(dir / "robot-wheel.json", R"({"name": "r", "wheel": {"radius": 1000}})");
  write_file(dir / "robot-tall.json", R"({"name": "r", "chassis": {"height": 1000}})");
  write_file(dir / "robot-rate.json", R"({"name": "r", "controller": {"rate": 0}})");
  write_file(dir / "robot-ticks.json", R"({"name": "r", "encoder": {"ticks": 4096.5}})");
  write_file(dir / "cell-1e30.json", R"({"name": "c", "size": 10, "cell_size": 1e30})");
  write_file(dir / "cell-1e300.json", R"({"name": "c", "size": 10, "cell_size": 1e300})");
  // data that hides or repeats
  write_file(dir / "neg-runs.json", R"({"runs": -5})");
  write_file(dir / "region-twice.json",
             R"({"name": "r", "size": 10, "moving_obstacles": [{"start": [3, 5], "region": [[3, 5], [3, 5]]}]})");
  write_file(dir / "deep.json", std::string(100, '[') + std::string(100, ']'));
  fs::create_directories(dir / "other-run");
  write_file(dir / "other-run" / "paths.csv", "algorithm,agent,step,x,y\nq,1,0,0,0\n");
  write_file(dir / "other-run" / "curves.csv", "attempt,algorithm,mean,std,se,min,max\n1,q,5,0,0,5,5\n");
  write_file(dir / "other-run" / "summary.json", R"({"world": {"name": "case-1b", "size": 10}})");
}

const std::string W = "--world w.json --quiet";

std::vector<Hostile> rows() {
  return {
      {"a 100000 × 100000 grid", "run --world huge-grid.json",
       "huge-grid.json: size: must be at most 1000 (got 100000)"},
      {"40 moving obstacles on a 1000 × 1000 grid", "run --world movers.json",
       "movers.json: moving_obstacles: 40 moving obstacles on 1000x1000 cells exceed the limit of 33554432 (moving "
       "obstacles × size²)"},
      {"a cell that is not a number", "run --world text-cell.json",
       "text-cell.json: obstacles[0][1]: expected an integer, got a string"},
      {"a truncated file", "run --world cut.json",
       "cut.json: line 1, column 25: not valid JSON (truncated?): syntax error while parsing object - unexpected end "
       "of input; expected '}'"},
      {"a number beyond double", "run --world overflow.json",
       "overflow.json: not valid JSON: number overflow parsing '1e400'"},
      {"a missing world file", "run --world nothere.json", "nothere.json: cannot open the file"},
      {"10⁹ runs in a spec", "run " + W + " --spec runs.json",
       "runs.json: runs: must be an integer in [1, 100000] (got 1000000000)"},
      {"a rate given as text in a spec", "run " + W + " --spec alpha.json",
       "alpha.json: alpha: expected a number, got a string"},
      {"an unknown algorithm in a sweep", "sweep sweep.json",
       "sweep.json: algorithms.1[0]: unknown algorithm 'dqn' (known: q, sarsa, phe-q, phe-sarsa, q-swarm, sarsa-swarm, "
       "phe-q-swarm, phe-sarsa-swarm, ffq, foe-q, minimax-q, nash-q, wolf-phc, all)"},
      {"a controller that never takes a command", "run " + W + " --env physics --robot robot-rate.json",
       "robot-rate.json: controller.rate: must be a finite number in [1, 1000] (got 0)"},
      {"half an encoder tick", "run " + W + " --env physics --robot robot-ticks.json",
       "robot-ticks.json: encoder.ticks: must be a whole number"},
      {"a negative wheel radius", "run " + W + " --env physics --robot robot-neg.json",
       "robot-neg.json: wheel.radius: must be a finite number in [0.005, 0.5] (got -1)"},
      {"a robot mass beyond double", "run " + W + " --env physics --robot robot-big.json",
       "robot-big.json: not valid JSON: number overflow parsing '1e400'"},
      {"10⁹ runs", "run " + W + " --runs 1000000000",
       "--runs: runs: must be an integer in [1, 100000] (got 1000000000)"},
      {"zero runs", "run " + W + " --runs 0", "--runs: runs: must be an integer in [1, 100000] (got 0)"},
      {"non-numeric runs", "run " + W + " --runs abc", "--runs: runs: expected an integer, got 'abc'"},
      {"negative attempts", "run " + W + " --attempts -5",
       "--attempts: attempts: must be an integer in [1, 10000000] (got -5)"},
      {"a step cap in scientific notation", "run " + W + " --max-steps 1e12",
       "--max-steps: max_steps: expected an integer, got '1e12'"},
      {"huge thread count", "run " + W + " --threads 99999",
       "--threads: Value 99999 not in range 0 to 1024 (see swarmnav --help)"},
      {"1000 agents", "run " + W + " --agents 1000", "--agents: agents: must be an integer in [1, 64] (got 1000)"},
      {"a negative seed", "run " + W + " --seed -1", "--seed: seed: expected an integer, got '-1'"},
      {"runs × attempts too many to log", "run " + W + " --runs 100000 --attempts 10000",
       "--runs: runs: runs × attempts × (agents + 1) = 2000000000 exceeds the limit 268435456 of logged attempt "
       "lengths"},
      {"a NaN rate", "run " + W + " --set alpha=nan", "--set: alpha: must be a finite number in [0, 1] (got nan)"},
      {"an infinite rate", "run " + W + " --set alpha=inf",
       "--set: alpha: must be a finite number in [0, 1] (got inf)"},
      {"a negative rate", "run " + W + " --set epsilon=-0.1",
       "--set: epsilon: must be a finite number in [0, 1] (got -0.1)"},
      {"gamma of 1.5", "run " + W + " --set gamma=1.5", "--set: gamma: must be a finite number in [0, 1) (got 1.5)"},
      {"an evaporation rate of 2", "run " + W + " --set phe_evaporation=2",
       "--set: phe_evaporation: must be a finite number in [0, 1] (got 2)"},
      {"an unknown algorithm", "run " + W + " --algo dqn",
       "--algo: algo: unknown algorithm 'dqn' (known: q, sarsa, phe-q, phe-sarsa, q-swarm, sarsa-swarm, phe-q-swarm, "
       "phe-sarsa-swarm, ffq, foe-q, minimax-q, nash-q, wolf-phc, all)"},
      {"an unknown env", "run " + W + " --env gym", "--env: env: expected grid | physics | model, got 'gym'"},
      {"an --out that is a file", "run " + W + " --out a-file", "--out: 'a-file' exists and is not a directory"},
      {"an --out that cannot be made", "run " + W + " --out /proc/swarmnav-out",
       "--out: cannot create '/proc/swarmnav-out': No such file or directory"},
      {"zero rollouts", "validate --world w.json --rollouts 0",
       "--rollouts: Value 0 not in range 1 to 10000 (see swarmnav --help)"},
      // names built into files, and text that would forge a second line
      {"an algorithm name that climbs out of --out", "render --world w.json --results evil --out o",
       "evil/paths.csv: line 2, algorithm: must not hold '/' or '\\'"},
      {"a sweep named ..", "sweep dots.json", "dots.json: name: must not start with '.'"},
      {"an escape sequence in a world name", "run --world esc.json",
       "esc.json: name: must hold no control, bidirectional or invalid UTF-8 character (got 'a\\x1b[2J')"},
      {"a right-to-left override in a world name", "run --world bidi.json",
       "bidi.json: name: must hold no control, bidirectional or invalid UTF-8 character (got '\\u{202e}gnp.exe')"},
      {"a NEXT LINE (U+0085) in a world name", "run --world nel.json",
       "nel.json: name: must hold no control, bidirectional or invalid UTF-8 character (got 'a\\u{0085}b')"},
      {"a newline in a file path", "run --world 'a\nb.json'", "a\\x0ab.json: cannot open the file"},
      {"an empty --world", "run --world ''", "--world: must not be empty (see swarmnav --help)"},
      // output folders and files
      {"an --out that is a folder swarmnav did not make (--out /etc)", "run " + W + " --out foreign",
       "--out: 'foreign' is not empty and holds no .swarmnav marker, so swarmnav did not make it: use a new or empty "
       "folder as --out"},
      {"a sweep into a run's folder", "sweep ok-sweep.json --quiet --out a-run",
       "--out: 'a-run' is a swarmnav run folder, not a sweep folder: use another --out"},
      {"a run into a sweep's folder", "run " + W + " --out a-sweep",
       "--out: 'a-sweep' is a swarmnav sweep folder, not a run folder: use another --out"},
      {"export over its own world file", "export --world w.json --out w.json",
       "--out: 'w.json' is not a glTF binary; remove it or choose another --out"},
      {"calibrate into a folder name", "calibrate --world w.json --samples 1 --out newdir/",
       "--out: 'newdir/' names a folder; give a file name"},
      // sweeps that look legal
      {"an algorithm listed twice in a sweep", "sweep dup-algo.json",
       "dup-algo.json: algorithms.1[1]: the same as algorithms.1[0] (\"q\"): a job is listed once"},
      {"two lists of the same algorithms in a sweep", "sweep dup-all.json",
       "dup-all.json: algorithms.2[1]: the same as algorithms.2[0] (\"q,sarsa\"): a job is listed once"},
      {"an agent count listed twice", "sweep dup-agents.json",
       "dup-agents.json: agents[1]: the same as agents[0] (1): a job is listed once"},
      {"0.1 and 0.10000000000000001 in a study", "sweep dup-vary.json",
       "dup-vary.json: vary.alpha[1]: the same as vary.alpha[0] (0.1): a job is listed once"},
      {"a sweep's parameters setting the agents", "sweep sweep-agents.json",
       "sweep-agents.json: parameters.agents: set by the sweep's \"agents\" list, not here"},
      // physical sense
      {"a wheel of 1000 m", "run " + W + " --env physics --robot robot-wheel.json",
       "robot-wheel.json: wheel.radius: must be a finite number in [0.005, 0.5] (got 1000)"},
      {"a chassis 1000 m high", "run " + W + " --env physics --robot robot-tall.json",
       "robot-tall.json: chassis.height: must be a finite number in [0.01, 2] (got 1000)"},
      {"five robots that may share a cell holding four", "validate " + W + " --algo q --agents 5",
       "w.json: cell_size: a 0.5 m cell holds 4 robots of radius 0.123709 m, and 5 may stand in one (shared cells hold "
       "every agent): fewer agents, a larger cell_size or agents_block"},
      {"a cell of 1e30 m", "run --world cell-1e30.json",
       "cell-1e30.json: cell_size: must be a finite number in [0.05, 10] metres (got 1e+30)"},
      {"a cell of 1e300 m", "run --world cell-1e300.json",
       "cell-1e300.json: cell_size: must be a finite number in [0.05, 10] metres (got 1e+300)"},
      {"a pheromone cap of 5e-324", "run " + W + " --set phe_max=5e-324",
       "--set: phe_max: must be at least 1e-06 (got 4.94066e-324)"},
      // data that hides, repeats or belongs elsewhere
      {"a spec's negative runs under --runs", "run " + W + " --spec neg-runs.json --runs 10",
       "neg-runs.json: runs: must be an integer in [1, 100000] (got -5)"},
      {"a region listing a cell twice", "run --world region-twice.json",
       "region-twice.json: moving_obstacles[0].region[1]: the region lists (3, 5) twice"},
      {"a file nested 100 levels deep", "run --world deep.json",
       "deep.json: nested deeper than 64 levels, the limit of an input"},
      {"results of another world", "render --world w.json --results other-run --out o",
       "other-run/summary.json: world: the results are of world 'case-1b', not of 'case-1a' (--world): give the world "
       "they were made on"},
      {"an image below the plots' minimum", "render --world w.json --results other-run --size 100 --out o",
       "--size: Value 100 not in range 134 to 4096 (see swarmnav --help)"},
  };
}

// docs/reliability.md's text with markdown's escaped pipes read back as pipes
std::string reliability_page() {
  std::string text = read_file(fs::path(SWARMNAV_WORLDS_DIR).parent_path() / "docs" / "reliability.md");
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

TEST(HostileInputTable, EveryRowIsInTheReliabilityPage) {
  const std::string text = reliability_page();
  for (const Hostile& h : rows()) {
    EXPECT_NE(text.find(std::string("| ") + h.what + " |"), std::string::npos)
        << "docs/reliability.md lacks the row: " << h.what;
    EXPECT_NE(text.find(h.message), std::string::npos) << "docs/reliability.md lacks the message: " << h.message;
  }
}

TEST_F(Cli, DivergingSwarmWeightsStopTheRunWithANumericalError) {
  // valid parameters whose dynamics are not: W = 10 makes the swarm velocities overflow
  write_fixtures(dir_);
  const Outcome o =
      run("run --world w.json --algo q-swarm --agents 2 --runs 1 --attempts 2500 --quiet --out r"
          " --set swarm_w=10 --set swarm_c1=100 --set swarm_c2=100 --set swarm_every=1");
  EXPECT_EQ(o.status, 3);
  EXPECT_THAT(o.err, StartsWith("error: numerical error: swarm exchange "));
  EXPECT_THAT(o.err, HasSubstr("swarm_w, swarm_c1 and swarm_c2 let the velocities diverge"));
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_FALSE(fs::exists(dir_ / "r"));  // the folder the run made went again
}
