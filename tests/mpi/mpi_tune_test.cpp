// the tuning over MPI ranks (src/mpi/mpi_tune.cpp): `mpirun -np N swarmnav tune` gives the
// thread pool's tune.json, and a refused folder stops every rank
#include "mpi_fixture.hpp"

using namespace cli_test;

namespace {

class MpiTune : public MpiCli {
 protected:
  fs::path spec(int seed = 5) const {
    return put("tune.json", R"({"name": "small", "algorithm": "sarsa", "worlds": [")" + world("case-1a") + R"("],
      "parameters": {"runs": 4, "attempts": 100, "max_steps": 400, "seed": )" +
                                std::to_string(seed) + R"(},
      "search": {"alpha": {"min": 0.02, "max": 1, "scale": "log"}, "epsilon": {"min": 0.01, "max": 0.5}},
      "budget": 10, "population": 4})");
  }
  std::string mpirun(int ranks, const fs::path& out) const {
    return mpirun_command(ranks, "tune " + quoted(spec().string()) + " --threads 1 --out " + quoted(out.string()));
  }
};

}  // namespace

TEST_F(MpiTune, TwoAndThreeRanksWriteTheThreadPoolsTuneJson) {
  const fs::path pool = dir_ / "pool";
  ASSERT_EQ(run("tune " + quoted(spec().string()) + " --threads 2 --quiet --out " + quoted(pool.string())).status, 0);
  for (int ranks : {2, 3}) {
    SCOPED_TRACE(ranks);
    const fs::path out = dir_ / ("ranks" + std::to_string(ranks));
    const Outcome o = shell(mpirun(ranks, out));
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_THAT(o.out, HasSubstr("small: 30 evaluations (30 now, 0 finished before)"));
    EXPECT_EQ(read_file(out / "tune.json"), read_file(pool / "tune.json"));
    EXPECT_TRUE(same_bytes(result_bytes(out), result_bytes(pool)));
  }
}

TEST_F(MpiTune, AFolderOfAnotherTuningStopsEveryRank) {
  const fs::path out = dir_ / "taken";
  ASSERT_EQ(run("tune " + quoted(spec(6).string()) + " --quiet --out " + quoted(out.string())).status, 0);
  const Outcome o = shell(mpirun(2, out));
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr("holds a different tuning"));
}
