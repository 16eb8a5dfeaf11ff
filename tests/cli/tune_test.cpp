// swarmnav tune end to end: the same tune.json on 1 and 2 threads, an objective worked out
// again from `swarmnav run`'s own files, a resume after kills, bad specs refused
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

using namespace cli_test;
using nlohmann::json;

namespace {

class Tune : public Cli {
 protected:
  // Q-learning on case I(a), three parameters, 12 evaluations per optimiser
  std::string spec_text(const std::string& extra = "") const {
    return R"({"name": "small", "algorithm": "q", "worlds": [")" + world("case-1a") + R"("],
      "parameters": {"runs": 4, "attempts": 120, "max_steps": 400, "seed": 5},
      "search": {"alpha": {"min": 0.02, "max": 1, "scale": "log"}, "epsilon": {"min": 0.01, "max": 0.5},
                 "gamma": {"min": 0.8, "max": 0.999}},
      "budget": 12, "population": 4)" +
           extra + "}";
  }
  fs::path spec(const std::string& extra = "") const { return put("tune.json", spec_text(extra)); }
  Outcome tune(const fs::path& file, const fs::path& out, int threads) const {
    return run("tune " + quoted(file.string()) + " --quiet --threads " + std::to_string(threads) + " --out " +
               quoted(out.string()));
  }
};

}  // namespace

TEST_F(Tune, OneAndTwoThreadsAndNoLanesWriteTheSameTuneJsonAndPlot) {
  const fs::path file = spec();
  ASSERT_EQ(tune(file, dir_ / "one", 1).status, 0);
  ASSERT_EQ(tune(file, dir_ / "two", 2).status, 0);
  // and with the runs one at a time, not in SIMD lanes
  ASSERT_EQ(
      run("tune " + quoted(file.string()) + " --quiet --simd off --out " + quoted((dir_ / "off").string())).status, 0);
  EXPECT_EQ(read_file(dir_ / "one" / "tune.json"), read_file(dir_ / "two" / "tune.json"));
  EXPECT_EQ(read_file(dir_ / "one" / "tune.png"), read_file(dir_ / "two" / "tune.png"));
  EXPECT_EQ(read_file(dir_ / "one" / "tune.json"), read_file(dir_ / "off" / "tune.json"));
  const json doc = json::parse(read_file(dir_ / "one" / "tune.json"));
  ASSERT_EQ(doc["evaluations"].size(), 36u);
  // each optimiser's best is the least of its own evaluations, its curve falling to it
  for (const char* m : {"ga", "firefly", "random"}) {
    double least = 1e300;
    for (const json& e : doc["evaluations"])
      if (e["optimizer"] == m) least = std::min(least, e["objective"].get<double>());
    EXPECT_EQ(doc["optimizers"][m]["objective"].get<double>(), least) << m;
    EXPECT_EQ(doc["optimizers"][m]["best_by_evaluation"].back().get<double>(), least) << m;
    EXPECT_EQ(doc["optimizers"][m]["best_by_evaluation"].size(), 12u) << m;
  }
}

// the objective of an evaluation, from the files `swarmnav run` writes at its point: the mean of
// evaluation.csv's means over the reference length, plus the share of greedy walks that fail
TEST_F(Tune, AnEvaluationsObjectiveIsTheOneItsRunGives) {
  ASSERT_EQ(tune(spec(), dir_ / "t", 2).status, 0);
  const json doc = json::parse(read_file(dir_ / "t" / "tune.json"));
  const json& e = doc["evaluations"][5];
  std::string sets;
  for (const auto& [name, value] : e["point"].items()) sets += " --set " + name + "=" + value.dump();
  const Outcome r =
      run("run --world " + world("case-1a") + " --algo q --runs 4 --attempts 120 --max-steps 400 --seed 5 --quiet" +
          sets + " --out " + quoted((dir_ / "run").string()));
  ASSERT_EQ(r.status, 0) << r.err;
  double sum = 0.0;
  int points = 0;
  for (const std::string& line : lines_of(read_file(dir_ / "run" / "evaluation.csv")))
    if (!line.starts_with("attempt")) sum += std::stod(split(line, ',')[2]), ++points;
  const json summary = json::parse(read_file(dir_ / "run" / "summary.json"));
  const json& q = summary["algorithms"]["q"];
  const double expected =
      sum / points / q["reference_length"].get<double>() + (1.0 - q["greedy_success"].get<double>());
  EXPECT_NEAR(e["objective"].get<double>(), expected, 1e-6 * expected);
}

TEST_F(Tune, AResumedTuningEndsWithTheSameBytes) {
  const fs::path file = spec();
  ASSERT_EQ(tune(file, dir_ / "whole", 2).status, 0);
  ASSERT_EQ(tune(file, dir_ / "broken", 2).status, 0);
  // as if killed after some evaluations: their records gone, and the results not yet written
  int removed = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "broken" / "evaluations"))
    if (e.path().filename().string().find("-1") != std::string::npos) fs::remove(e.path()), ++removed;
  fs::remove(dir_ / "broken" / "tune.json");
  fs::remove(dir_ / "broken" / "tune.png");
  ASSERT_GT(removed, 0);
  const Outcome again = run("tune " + quoted(file.string()) + " --out " + quoted((dir_ / "broken").string()));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_THAT(again.out,
              HasSubstr("(" + std::to_string(removed) + " now, " + std::to_string(36 - removed) + " finished before)"));
  EXPECT_TRUE(same_bytes(result_bytes(dir_ / "broken"), result_bytes(dir_ / "whole")));
  // another spec into the same folder is refused, and the folder left as it was
  const Outcome other =
      run("tune " + quoted(spec(R"(, "seed": 9)").string()) + " --out " + quoted((dir_ / "broken").string()));
  EXPECT_EQ(other.status, 2);
  EXPECT_THAT(other.err, HasSubstr("holds a different tuning"));
  EXPECT_TRUE(same_bytes(result_bytes(dir_ / "broken"), result_bytes(dir_ / "whole")));
}

TEST_F(Tune, KilledAtSeveralPointsAndResumedGivesTheSameBytes) {
  // evaluations long enough for the kills to land in the tuning's middle
  const fs::path file = put("long.json", R"({"name": "long", "algorithm": "sarsa", "worlds": [")" + world("case-3a") +
                                             R"("], "parameters": {"runs": 32, "attempts": 600, "max_steps": 3000,
      "seed": 2}, "search": {"alpha": {"min": 0.02, "max": 1, "scale": "log"}, "epsilon": {"min": 0.01, "max": 0.5}},
      "budget": 16, "population": 4})");
  ASSERT_EQ(tune(file, dir_ / "whole", 2).status, 0);
  killed("tune", file, dir_ / "broken", "KILL", 0.4);
  EXPECT_FALSE(fs::exists(dir_ / "broken" / "tune.json")) << "the first kill came after the end: too short a tuning";
  killed("tune", file, dir_ / "broken", "KILL", 0.8);
  const int interrupted = killed("tune", file, dir_ / "broken", "INT", 1.0);
  if (interrupted != 0) {  // it may have finished in time; otherwise it stops and says how to resume
    EXPECT_EQ(interrupted, 130);
    EXPECT_THAT(read_file(dir_ / "killed.err"), HasSubstr("run the same command again to resume"));
  }
  ASSERT_EQ(tune(file, dir_ / "broken", 2).status, 0);
  EXPECT_TRUE(same_bytes(result_bytes(dir_ / "broken"), result_bytes(dir_ / "whole")));
}

TEST_F(Tune, BadSpecsAreRefusedNamingTheField) {
  const auto bad = [&](const std::string& extra, const std::vector<std::string>& names) {
    expect_bad_input("tune " + quoted(spec(extra).string()), names);
  };
  bad(R"(, "budget": 0)", {"tune.json: budget:"});
  bad(R"(, "population": 0)", {"tune.json: population:"});
  bad(R"(, "optimizers": ["ga", "simplex"])", {"optimizers[1]", "unknown optimiser"});
  bad(R"(, "objective": "speed")", {"tune.json: objective:"});
  bad(R"(, "rescore": {"seed": 5})", {"rescore.seed", "new seeds"});
  bad(R"(, "failure_penalty": -1)", {"failure_penalty"});
  const auto search = [&](const std::string& body, const std::vector<std::string>& names) {
    std::string text = spec_text();
    const std::size_t at = text.find("\"search\""), end = text.find("},\n      \"budget\"");
    text.replace(at, end + 1 - at, "\"search\": " + body);
    expect_bad_input("tune " + quoted(put("search.json", text).string()), names);
  };
  search(R"({"alpha": {"min": 0.5, "max": 0.1}})", {"search.alpha:", "min 0.5 > max 0.1"});
  search(R"({"learning_speed": {"min": 0.1, "max": 0.5}})", {"search.learning_speed:", "not a numeric"});
  search(R"({"runs": {"min": 1, "max": 5}})", {"search.runs:", "not a numeric learning parameter"});
  search(R"({"exploration": {"min": 0, "max": 1}})", {"search.exploration:"});
  search(R"({"alpha": {"min": 0.1, "max": 2}})", {"search.alpha.max:"});
  search(R"({"alpha": {"min": 0, "max": 0.5, "scale": "log"}})", {"search.alpha:", "log scale needs min > 0"});
  search(R"({})", {"search:", "1 to 64"});
}
