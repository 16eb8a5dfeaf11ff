// the MPI sweep end to end (src/mpi/mpi_sweep.cpp): `mpirun -np N swarmnav sweep` gives the
// thread pool's bytes, every rank runs jobs, a rank killed mid-sweep loses only its job
#include <csignal>
#include <thread>

#include "mpi_fixture.hpp"

using namespace cli_test;

namespace {

class MpiSweep : public MpiCli {
 protected:
  fs::path spec(int runs) const { return put("small.json", small_sweep_spec(runs)); }
  std::string mpirun(int ranks, const fs::path& spec_file, const fs::path& out) const {
    return mpirun_command(ranks, "sweep " + quoted(spec_file.string()) + " --threads 1 --out " + quoted(out.string()));
  }
  // the pid of rank `rank` of a sweep writing into `out`, 0 while there is none
  static int rank_pid(int rank, const fs::path& out) {
    for (const auto& e : fs::directory_iterator("/proc")) {
      const std::string name = e.path().filename();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      const std::string cmdline = read_file(e.path() / "cmdline"), environ = read_file(e.path() / "environ");
      const std::string want = std::string("OMPI_COMM_WORLD_RANK=") + std::to_string(rank) + '\0';
      if (cmdline.find(out.string()) != std::string::npos && cmdline.find("sweep") != std::string::npos &&
          ("\0" + environ).find('\0' + want) != std::string::npos)
        return std::stoi(name);
    }
    return 0;
  }
};

// "jobs per rank: 4, 8" out of the closing line
std::vector<int> jobs_per_rank(const std::string& out) {
  const std::string key = "jobs per rank: ";
  const std::size_t at = out.find(key);
  std::vector<int> jobs;
  if (at == std::string::npos) return jobs;
  for (const std::string& part : split(out.substr(at + key.size(), out.find(')', at) - at - key.size()), ','))
    jobs.push_back(std::stoi(part));
  return jobs;
}

}  // namespace

TEST_F(MpiSweep, TwoAndThreeRanksWriteTheThreadPoolsBytes) {
  const fs::path file = spec(20), pool = dir_ / "pool";
  ASSERT_EQ(run("sweep " + quoted(file.string()) + " --threads 2 --quiet --out " + quoted(pool.string())).status, 0);
  for (int ranks : {2, 3}) {
    SCOPED_TRACE(ranks);
    const fs::path out = dir_ / ("ranks-" + std::to_string(ranks));
    const Outcome o = shell(mpirun(ranks, file, out));
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_TRUE(same_bytes(result_bytes(out), result_bytes(pool)));
    // the closing line, on rank 0 alone, counts every rank's jobs: each ran at least one
    EXPECT_EQ(std::count(o.out.begin(), o.out.end(), '\n'), 1) << o.out;
    const std::vector<int> jobs = jobs_per_rank(o.out);
    ASSERT_EQ(jobs.size(), static_cast<std::size_t>(ranks)) << o.out;
    int sum = 0;
    for (int j : jobs) {
      EXPECT_GE(j, 1) << o.out;
      sum += j;
    }
    EXPECT_EQ(sum, 12);
    // the progress lines come from rank 0 only: one per job
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n') >= 12, true);
    EXPECT_THAT(o.err, HasSubstr("sweep: 12/12 jobs"));
  }
}

TEST_F(MpiSweep, TheTwinsDrivesSharedOnARankGiveThePoolsBytes) {
  // four jobs of one world and agent count on two ranks: each rank's jobs share its cache of
  // the twin's drives; the validations are the thread pool's, byte for byte
  const fs::path file = put("twin.json", R"({"name": "twin", "worlds": [")" + world("case-1a") + R"("], "agents": [1],
    "algorithms": {"1": ["q", "sarsa", "phe-q", "phe-sarsa"]}, "parameters": {"runs": 2, "attempts": 300, "max_steps": 400, "seed": 3},
    "physical_twin": {"rollouts": 2}})");
  const fs::path pool = dir_ / "pool", out = dir_ / "ranks";
  ASSERT_EQ(run("sweep " + quoted(file.string()) + " --threads 2 --quiet --out " + quoted(pool.string())).status, 0);
  const Outcome o = shell(mpirun(2, file, out));
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_TRUE(fs::is_regular_file(out / "jobs" / "case-1a-1a-phe-sarsa" / "validation.json"));
  EXPECT_TRUE(same_bytes(result_bytes(out), result_bytes(pool)));
}

TEST_F(MpiSweep, AKilledRankLosesOnlyItsJobAndTheSweepResumes) {
  const fs::path file = spec(300), pool = dir_ / "pool", out = dir_ / "killed";
  ASSERT_EQ(run("sweep " + quoted(file.string()) + " --threads 2 --quiet --out " + quoted(pool.string())).status, 0);
  std::thread sweep([&] { shell(mpirun(2, file, out)); });
  // rank 1 killed as soon as it has been running for a while
  int pid = 0;
  for (int i = 0; i < 200 && (pid = rank_pid(1, out)) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_NE(pid, 0) << "rank 1 never started";
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  ::kill(pid, SIGKILL);
  sweep.join();
  std::size_t finished = 0;
  for (const auto& e : fs::directory_iterator(out / "jobs")) finished += !e.path().filename().string().starts_with(".");
  EXPECT_LT(finished, 12u) << "the kill came after the end: the sweep is too short for this test";
  // the same command again: only what was lost runs, and the bytes are the thread pool's
  const Outcome again = shell(mpirun(2, file, out));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr(std::to_string(finished) + " finished before"));
  for (const auto& e : fs::directory_iterator(out / "jobs"))
    EXPECT_FALSE(e.path().filename().string().starts_with(".swarmnav-staging-")) << e.path();
  EXPECT_TRUE(same_bytes(result_bytes(out), result_bytes(pool)));
}

TEST_F(MpiSweep, BadInputIsOneLineFromRankZero) {
  const fs::path bad = put("bad.json", R"({"name": "x", "worlds": [], "agents": [1]})");
  const Outcome o = shell(mpirun(2, bad, dir_ / "out"));
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.out, "");
  std::size_t errors = 0;
  for (const std::string& line : lines_of(o.err)) errors += line.starts_with("error: ");
  EXPECT_EQ(errors, 1u) << o.err;
  EXPECT_THAT(o.err, HasSubstr("error: " + bad.string() + ": worlds: "));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}
