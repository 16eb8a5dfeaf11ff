// what the MPI tests share: swarmnav under mpirun, its output captured
#pragma once

#include "../cli/cli_fixture.hpp"

namespace cli_test {

class MpiCli : public Cli {
 protected:
  // the command line of `ranks` ranks running `swarmnav <args>` (as root OpenMPI wants its
  // consent; beyond the 2 cores here, --oversubscribe)
  std::string mpirun_command(int ranks, const std::string& args) const {
    return std::string(SWARMNAV_MPIEXEC) + " --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " " +
           quoted(bin_) + " " + args;
  }
  Outcome shell(const std::string& cmd) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const int raw = std::system(("cd " + quoted(dir_.string()) + " && " + cmd + " >" + quoted(out.string()) + " 2>" +
                                 quoted(err.string()) + " </dev/null")
                                    .c_str());
    return {raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(out), read_file(err)};
  }
};

}  // namespace cli_test
