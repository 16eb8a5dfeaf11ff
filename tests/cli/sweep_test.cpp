// swarmnav sweep end to end: every job's files, resume after kills, a changed spec refused,
// progress lines on a pipe
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <fstream>
#include <thread>

#include "cli_fixture.hpp"

using namespace cli_test;
using nlohmann::json;

namespace {

class Sweep : public Cli {
 protected:
  fs::path spec(int runs = 6) const { return put("small.json", small_sweep_spec(runs)); }
};

}  // namespace

TEST_F(Sweep, RunsEveryJobAndWritesProgressOnAPipe) {
  const fs::path out = dir_ / "a";
  const Outcome o = run("sweep " + quoted(spec().string()) + " --out " + quoted(out.string()));
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("small: 12 jobs (12 run now, 0 finished before)"));
  // stderr is a file here: one plain progress line per job, the last one 12/12
  const std::vector<std::string> lines = lines_of(o.err);
  ASSERT_EQ(lines.size(), 12u) << o.err;
  EXPECT_THAT(lines.back(), StartsWith("sweep: 12/12 jobs, "));
  // each job a whole run directory, named world-agents-algorithm
  for (const char* id : {"case-1a-1a-q", "case-2a-1a-phe-q", "case-3a-2a-q-swarm", "case-3a-2a-sarsa"})
    for (const char* file : {"curves.csv", "paths.csv", "summary.json", "timing.json"})
      EXPECT_TRUE(fs::is_regular_file(out / "jobs" / id / file)) << id << "/" << file;
  EXPECT_TRUE(fs::is_regular_file(out / "jobs" / "case-1a-2a-sarsa" / "agent_curves.csv"));
  // run again: every job is found finished, nothing changes
  const auto before = result_bytes(out);
  const Outcome again = run("sweep " + quoted(spec().string()) + " --out " + quoted(out.string()));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("(0 run now, 12 finished before)"));
  EXPECT_TRUE(same_bytes(result_bytes(out), before));
}

TEST_F(Sweep, KilledAtSeveralPointsAndResumedGivesTheSameBytes) {
  // runs enough for the sweep to take seconds: the kills land in its middle
  const fs::path file = spec(150), whole = dir_ / "whole", broken = dir_ / "broken";
  ASSERT_EQ(run("sweep " + quoted(file.string()) + " --threads 2 --quiet --out " + quoted(whole.string())).status, 0);
  // SIGKILL at growing times (each start resumes the last), then SIGINT, then to the end
  killed("sweep", file, broken, "KILL", 0.4);
  std::size_t finished = 0;
  // (a slow start, under a sanitizer say, may be killed before it made its folder: also a kill point)
  if (fs::exists(broken / "jobs"))
    for (const auto& e : fs::directory_iterator(broken / "jobs"))
      finished += !e.path().filename().string().starts_with(".");
  EXPECT_LT(finished, 12u) << "the first kill came after the end: the sweep is too short for this test";
  for (double t : {0.5, 0.7}) killed("sweep", file, broken, "KILL", t);
  const int interrupted =
      killed("sweep", file, broken, "INT", 1.0);  // after the handler is set, even under a sanitizer
  if (interrupted != 0) {  // it may have finished in time; otherwise it stops and says how to resume
    EXPECT_EQ(interrupted, 130);
    EXPECT_THAT(read_file(dir_ / "killed.err"), HasSubstr("run the same command again to resume"));
  }
  const Outcome rest = run("sweep " + quoted(file.string()) + " --threads 2 --out " + quoted(broken.string()));
  ASSERT_EQ(rest.status, 0) << rest.err;
  // no staging folder left, and the same bytes as the sweep that ran through (timing aside)
  for (const auto& e : fs::directory_iterator(broken / "jobs"))
    EXPECT_FALSE(e.path().filename().string().starts_with(".swarmnav-staging-")) << e.path();
  EXPECT_TRUE(same_bytes(result_bytes(broken), result_bytes(whole)));
}

TEST_F(Sweep, AStartKilledWhileWritingLeavesNoTemporaryInTheResults) {
  // SIGKILL between a file's staging and its rename (the kill test above lands there only
  // now and then): the sweep's record and a world staged, nothing renamed yet
  const fs::path file = spec(2), whole = dir_ / "whole", broken = dir_ / "broken";
  ASSERT_EQ(run("sweep " + quoted(file.string()) + " --quiet --out " + quoted(whole.string())).status, 0);
  fs::create_directories(broken / "worlds");
  std::ofstream(broken / ".swarmnav") << "swarmnav sweep\n";  // the claim's marker comes first
  std::ofstream(broken / ".swarmnav-tmp-sweep.json-Xy12Z9") << "{";
  std::ofstream(broken / "worlds" / ".swarmnav-tmp-case-1a.json-Qw34Er") << "{";
  ASSERT_EQ(run("sweep " + quoted(file.string()) + " --quiet --out " + quoted(broken.string())).status, 0);
  EXPECT_TRUE(same_bytes(result_bytes(broken), result_bytes(whole)));
  // the same for a killed report
  std::ofstream(broken / ".swarmnav-tmp-REPORT.md-Ab12Cd") << "#";
  const fs::path claims =
      put("claims.json", R"({"claims": [{"id": "a", "text": "t", "worlds": ["case-1a"], "agents": [1],
      "algorithms": ["q"], "metric": "converged_length", "test": "at_most", "threshold": 18.0}]})");
  ASSERT_EQ(run("report " + quoted(broken.string()) + " --claims " + quoted(claims.string())).status, 0);
  EXPECT_FALSE(fs::exists(broken / ".swarmnav-tmp-REPORT.md-Ab12Cd"));
  EXPECT_TRUE(fs::is_regular_file(broken / "REPORT.md"));
}

TEST_F(Sweep, ReportWithoutClaimsFileEvaluatesTheThesisClaimsBuiltIn) {
  // run far from the repository: the thesis's claims come with the binary, one row each
  const fs::path out = dir_ / "r";
  ASSERT_EQ(run("sweep " + quoted(spec(2).string()) + " --quiet --out " + quoted(out.string())).status, 0);
  const Outcome o = run("report " + quoted(out.string()));
  ASSERT_EQ(o.status, 0) << o.err;
  const json thesis = json::parse(read_file(fs::path(SWARMNAV_WORLDS_DIR) / ".." / "experiments" / "claims.json"));
  const std::string md = read_file(out / "REPORT.md");
  ASSERT_GT(thesis["claims"].size(), 30u);
  for (const json& c : thesis["claims"])
    EXPECT_NE(md.find("| " + c["text"].get<std::string>() + " |"), std::string::npos) << c["id"];
}

TEST_F(Sweep, TheRunsOfOneJobSpreadOverThreadsWithTheSameBytes) {
  // one job and three threads: the pool takes the job's runs, not the job, and the logs
  // land in run order whichever thread ran them
  const fs::path file = put("one.json", R"({
      "name": "one", "worlds": [")" + world("case-3a") +
                                            R"("], "agents": [2], "algorithms": {"2": ["phe-sarsa"]},
      "parameters": {"runs": 9, "attempts": 120, "max_steps": 400, "seed": 5}
    })");
  const fs::path serial = dir_ / "serial", spread = dir_ / "spread";
  ASSERT_EQ(run("sweep " + quoted(file.string()) + " --threads 1 --quiet --out " + quoted(serial.string())).status, 0);
  ASSERT_EQ(run("sweep " + quoted(file.string()) + " --threads 3 --quiet --out " + quoted(spread.string())).status, 0);
  EXPECT_TRUE(same_bytes(result_bytes(spread), result_bytes(serial)));
  const json timing = json::parse(read_file(spread / "jobs" / "case-3a-2a-phe-sarsa" / "timing.json"));
  EXPECT_EQ(timing["threads"], 3);
}

TEST_F(Sweep, AChangedSpecIsRefusedAndBadSpecsAreNamed) {
  const fs::path out = dir_ / "c";
  ASSERT_EQ(run("sweep " + quoted(spec(2).string()) + " --quiet --out " + quoted(out.string())).status, 0);
  // the same folder with another run count: refused, nothing mixed in
  const auto before = result_bytes(out);
  const Outcome o = run("sweep " + quoted(spec(3).string()) + " --out " + quoted(out.string()));
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.err, HasSubstr("holds the results of a different sweep"));
  EXPECT_TRUE(same_bytes(result_bytes(out), before));
  // bad specs name the file and the field
  const fs::path bad =
      put("bad.json", R"({"name": "b", "worlds": [")" + world("case-1a") +
                          R"("], "agents": [1], "algorithms": {"1": ["q"]}, "parameters": {"runs": 0}})");
  expect_bad_input("sweep " + quoted(bad.string()), {"bad.json: runs: must be an integer"});
  const fs::path nolist = put("nolist.json", R"({"name": "b", "worlds": [")" + world("case-1a") +
                                                 R"("], "agents": [1, 2], "algorithms": {"1": ["q"]}})");
  expect_bad_input("sweep " + quoted(nolist.string()), {"nolist.json: algorithms.2: missing"});
  const fs::path noworld =
      put("noworld.json", R"({"name": "b", "worlds": ["absent.json"], "agents": [1], "algorithms": {"1": ["q"]}})");
  expect_bad_input("sweep " + quoted(noworld.string()), {"absent.json"});
  const fs::path swarm1 = put("swarm1.json", R"({"name": "b", "worlds": [")" + world("case-1a") +
                                                 R"("], "agents": [1], "algorithms": {"1": ["q-swarm"]}})");
  expect_bad_input("sweep " + quoted(swarm1.string()), {"q-swarm"});
  // jobs that run side by side hold their memory together: two jobs of about 7 GiB each (64
  // agents' tables on a 1000 x 1000 grid) pass one by one, not two at once
  const fs::path big = put("big.json", R"({"name": "big", "size": 1000})");
  const fs::path twice =
      put("twice.json",
          R"({"name": "t", "worlds": [")" + big.string() +
              R"("], "agents": [64], "algorithms": {"64": ["q", "sarsa"]}, "parameters": {"runs": 1, "attempts": 1}})");
  expect_bad_input(
      "sweep " + quoted(twice.string()) + " --threads 2",
      {"--threads: the sweep's 2 largest jobs at once would need about", "more than the limit of 8192 MiB"});
}

TEST_F(Sweep, ReportWritesTheClaimsTablesAndPlots) {
  const fs::path out = dir_ / "r";
  ASSERT_EQ(run("sweep " + quoted(spec(2).string()) + " --quiet --out " + quoted(out.string())).status, 0);
  const fs::path claims = put("claims.json", R"({"claims": [
    {"id": "a", "text": "case I(a) one agent: q and phe-q find 18", "worlds": ["case-1a"], "agents": [1],
     "algorithms": ["q", "phe-q"], "metric": "greedy_length_mean", "test": "at_most", "threshold": 18.0},
    {"id": "b", "text": "case I(a) four agents", "worlds": ["case-1a"], "agents": [4],
     "algorithms": ["q"], "metric": "converged_length", "test": "at_least", "threshold": 1}]})");
  const Outcome o = run("report " + quoted(out.string()) + " --claims " + quoted(claims.string()));
  ASSERT_EQ(o.status, 0) << o.err;
  const std::string md = read_file(out / "REPORT.md");
  EXPECT_NE(md.find("| case I(a) one agent: q and phe-q find 18 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| case I(a) four agents | base |  | case-1a 4a q missing | **not comparable** |"),
            std::string::npos)
      << md;
  // a plot per case and agent count (3 worlds x 2 counts), a snapshot per job (12), from the
  // worlds the sweep keeps beside its jobs
  int plots = 0, evaluations = 0, snapshots = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    plots += e.path().filename().string().starts_with("curves-");
    evaluations += e.path().filename().string().starts_with("evaluation-");
    snapshots += e.path().filename().string().starts_with("snapshot-");
  }
  EXPECT_EQ(plots, 6);
  EXPECT_EQ(evaluations, 6);  // and the evaluation curves beside them
  EXPECT_EQ(snapshots, 12);
  // the report again on the same sweep: the same bytes
  const std::string plot = read_file(out / "evaluation-case-1a-1a.png");
  ASSERT_EQ(run("report " + quoted(out.string()) + " --claims " + quoted(claims.string())).status, 0);
  EXPECT_EQ(read_file(out / "REPORT.md"), md);
  EXPECT_EQ(read_file(out / "evaluation-case-1a-1a.png"), plot);
  EXPECT_TRUE(fs::is_regular_file(out / "worlds" / "case-3a.json"));
  EXPECT_NE(md.find("![q](snapshot-case-1a-1a-q.png)"), std::string::npos);
  EXPECT_NE(md.find("## Cohesion (multi-agent jobs)"), std::string::npos);
  // a bad claims file is named, nothing written
  const fs::path bad = put("bad-claims.json", R"({"claims": [{"id": "a", "text": "t", "worlds": ["w"], "agents": [1],
    "algorithms": ["q"], "metric": "speed", "test": "at_most", "threshold": 1}]})");
  fs::remove(out / "REPORT.md");
  const Outcome b = run("report " + quoted(out.string()) + " --claims " + quoted(bad.string()));
  EXPECT_EQ(b.status, 2);
  EXPECT_THAT(b.err, HasSubstr("bad-claims.json: claims[0].metric: unknown metric speed"));
  EXPECT_FALSE(fs::exists(out / "REPORT.md"));
}

TEST_F(Sweep, AParameterStudyRunsEveryValueAndIsPlotted) {
  const fs::path file = put("study.json", R"({"name": "study", "worlds": [")" + world("case-1b") + R"("], "agents": [1],
    "algorithms": {"1": ["q", "sarsa"]}, "parameters": {"runs": 2, "attempts": 100},
    "vary": {"alpha": [0.05, 0.1, 0.2], "gamma": [0.9, 0.99]}})");
  const fs::path out = dir_ / "s";
  const Outcome o = run("sweep " + quoted(file.string()) + " --out " + quoted(out.string()));
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("study: 10 jobs"));  // 2 algorithms x (3 + 2 values)
  EXPECT_TRUE(fs::is_directory(out / "jobs" / "case-1b-1a-sarsa-alpha=0.2"));
  // each job ran with its value, the other parameter at its base
  const std::string summary = read_file(out / "jobs" / "case-1b-1a-q-gamma=0.9" / "summary.json");
  EXPECT_THAT(summary, HasSubstr("\"gamma\": 0.9,"));
  EXPECT_THAT(summary, HasSubstr("\"alpha\": 0.1,"));
  const fs::path claims = put("none.json", R"({"claims": []})");
  ASSERT_EQ(run("report " + quoted(out.string()) + " --claims " + quoted(claims.string())).status, 0);
  EXPECT_THAT(read_file(out / "REPORT.md"), HasSubstr("## Parameter studies"));
  EXPECT_TRUE(fs::is_regular_file(out / "study-case-1b-1a-alpha.png"));
  EXPECT_TRUE(fs::is_regular_file(out / "study-case-1b-1a-gamma.png"));
  // a value its parameter refuses is named before anything runs
  const fs::path bad = put("bad-study.json", R"({"name": "b", "worlds": [")" + world("case-1b") + R"("], "agents": [1],
    "algorithms": {"1": ["q"]}, "vary": {"alpha": [0.1, 7]}})");
  expect_bad_input("sweep " + quoted(bad.string()), {"vary.alpha[1]", "alpha"});
}

TEST_F(Sweep, StaticCasesAreDrivenByRobotsAndGoalBandsReportedPerCell) {
  const fs::path file =
      put("twin.json", R"({"name": "twin", "worlds": [")" + world("case-1a") + R"(", ")" + world("case-3a") + R"("],
    "agents": [1], "algorithms": {"1": ["q"]}, "parameters": {"runs": 2, "attempts": 300, "max_steps": 400, "seed": 3},
    "physical_twin": {"rollouts": 2}})");
  const fs::path out = dir_ / "t";
  ASSERT_EQ(run("sweep " + quoted(file.string()) + " --quiet --out " + quoted(out.string())).status, 0);
  // the static case has its twin, the moving-goal case none
  const fs::path twin = out / "jobs" / "case-1a-1a-q" / "validation.json";
  ASSERT_TRUE(fs::is_regular_file(twin));
  EXPECT_TRUE(fs::is_regular_file(out / "jobs" / "case-1a-1a-q" / "poses.csv"));
  EXPECT_FALSE(fs::exists(out / "jobs" / "case-3a-1a-q" / "validation.json"));
  // the twin retrains runs 0 and 1 with the job's seeds: its cell-model makespan is the job's
  const json v = json::parse(read_file(twin)),
             s = json::parse(read_file(out / "jobs" / "case-1a-1a-q" / "summary.json"));
  EXPECT_EQ(v["rollouts"], 2);
  EXPECT_DOUBLE_EQ(v["grid_steps_mean"].get<double>(), s["algorithms"]["q"]["greedy_length_mean"].get<double>());
  // a goal band: one greedy evaluation per band cell (20 in case III(a)); a fixed goal none
  const json band = json::parse(read_file(out / "jobs" / "case-3a-1a-q" / "summary.json"));
  ASSERT_EQ(band["algorithms"]["q"]["greedy_by_goal"].size(), 20u);
  EXPECT_EQ(band["algorithms"]["q"]["greedy_by_goal"][0]["goal"], json::parse("[0, 8]"));
  EXPECT_FALSE(s["algorithms"]["q"].contains("greedy_by_goal"));
  const fs::path claims = put("none.json", R"({"claims": []})");
  ASSERT_EQ(run("report " + quoted(out.string()) + " --claims " + quoted(claims.string())).status, 0);
  const std::string md = read_file(out / "REPORT.md");
  EXPECT_THAT(md, HasSubstr("## Physical twin (static cases)"));
  EXPECT_THAT(md, HasSubstr("| case-1a | 1 | q | 2 | "));
  EXPECT_THAT(md, HasSubstr("## Goal bands: per goal cell"));
  // the optimum to (0, 8) from (0, 0) in III(a) is 8 steps straight up (BFS by hand)
  EXPECT_THAT(md, HasSubstr("| (0, 8) | 8 |"));
  EXPECT_THAT(md, HasSubstr("Optimal makespan over the band, the goal known: 8 to 18 steps; not observed, the least "
                            "expected makespan of any search is 17.5"));
}

TEST_F(Sweep, ReportLeavesOutFoldersThatAreNotItsJobs) {
  // the report takes the jobs the sweep's jobs.json lists; a folder put beside them is named,
  // not reported; a job whose world copy is gone is refused, not silently undrawn
  const fs::path out = dir_ / "r";
  const fs::path one = put("one.json", R"({"name": "one", "worlds": [")" + world("case-1a") + R"("], "agents": [1],
      "algorithms": {"1": ["q"]}, "parameters": {"runs": 2, "attempts": 50, "max_steps": 300}})");
  ASSERT_EQ(run("sweep " + quoted(one.string()) + " --quiet --out " + quoted(out.string())).status, 0);
  EXPECT_EQ(json::parse(read_file(out / "jobs.json")).at("jobs"), json::array({"case-1a-1a-q"}));
  fs::copy(out / "jobs" / "case-1a-1a-q", out / "jobs" / "case-1a-1a-stranger", fs::copy_options::recursive);
  const Outcome o = run("report " + quoted(out.string()));
  ASSERT_EQ(o.status, 0) << o.err;
  const std::string md = read_file(out / "REPORT.md");
  EXPECT_THAT(md, HasSubstr("1 folders in jobs/ are not jobs of this sweep's spec (jobs.json) and are not reported: "
                            "`case-1a-1a-stranger`"));
  EXPECT_FALSE(fs::exists(out / "snapshot-case-1a-1a-stranger.png"));
  EXPECT_TRUE(fs::exists(out / "snapshot-case-1a-1a-q.png"));
  fs::remove(out / "worlds" / "case-1a.json");
  expect_refused("report " + quoted(out.string()),
                 (out / "worlds" / "case-1a.json").string() +
                     ": missing: the sweep's copy of world case-1a, on which job case-1a-1a-q's paths are drawn");
}

TEST_F(Sweep, AJobTooLargeIsRefusedBeforeAnyFolderIsMade) {
  // the memory check (of each job at the threads it may share) comes before sweep.json,
  // worlds/ or jobs/ exist
  put("k.json", R"({"name": "k", "size": 1000})");
  const fs::path big = put("big.json", R"({"name": "big", "worlds": ["k.json"], "agents": [64],
      "algorithms": {"64": ["q"]}, "parameters": {"runs": 2, "attempts": 1, "max_steps": 10}})");
  const Outcome o = run("sweep " + quoted(big.string()) + " --threads 2 --out " + quoted((dir_ / "b").string()));
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr("MiB"));
  EXPECT_FALSE(fs::exists(dir_ / "b"));
}

TEST_F(Sweep, ASecondWriterIntoTheSameFolderIsRefused) {
  // a long sweep holds its folder's lock while it runs: a second sweep into it is refused with
  // exit 2; once the first has stopped, the folder can be claimed again
  const fs::path out = dir_ / "locked", pid_file = dir_ / "first.pid";
  const fs::path spec_file =
      put("long.json", R"({"name": "long", "worlds": [")" + world("case-4b") + R"("], "agents": [1],
      "algorithms": {"1": ["phe-sarsa"]}, "parameters": {"runs": 100}})");
  const std::string first = "cd " + cli_test::quoted(dir_.string()) + " && { " + cli_test::quoted(bin_) + " sweep " +
                            cli_test::quoted(spec_file.string()) + " --quiet --threads 1 --out " +
                            cli_test::quoted(out.string()) + " >/dev/null 2>&1 & echo $! > " +
                            cli_test::quoted(pid_file.string()) + "; }";
  ASSERT_EQ(std::system(first.c_str()), 0);
  for (int i = 0; i < 500 && !fs::exists(out / "sweep.json"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const Outcome second = run("sweep " + quoted(spec_file.string()) + " --quiet --out " + quoted(out.string()));
  EXPECT_EQ(second.status, 2) << second.err;
  EXPECT_EQ(second.err, "error: --out: '" + out.string() +
                            "' is being written by another swarmnav process: wait for it, or use another --out\n");
  const pid_t pid = static_cast<pid_t>(std::stol(read_file(pid_file)));
  ::kill(pid, SIGINT);
  for (int i = 0; i < 500 && ::kill(pid, 0) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const Outcome after = run("report " + quoted(out.string()));
  EXPECT_EQ(after.err.find("being written by another"), std::string::npos) << after.err;
}
