// output folders and files: where a command may write, claimed before it writes and given back
// as it was found if the command fails (docs/reliability.md "Output folders and files")
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace swarmnav {

// what is written in a folder, recorded in its marker file (.swarmnav): a folder of one kind is
// never written by a command of another
// (a run's folder takes its validation too: validate writes beside its own run's results)
enum class OutputKind { run, sweep, renders, tune };

// An output folder, claimed for the object's lifetime. The claim
// - creates the folder and its parents, or accepts an existing folder that is empty, carries
//   the marker of `kind`, or (written before markers existed) holds `record`, the file by which
//   the command recognises its own results (summary.json, sweep.json; empty: none);
// - refuses, as InputError naming `flag`, a file where the folder goes, a folder it cannot
//   write, one that holds one of `names` as something other than a regular file, a non-empty
//   folder without the marker, a folder of another kind, and a folder another swarmnav
//   process holds (an advisory flock, released with the object);
// - writes the marker and removes the temporaries a killed writer left.
// Destroyed without keep() (the command failed, or was stopped), it removes what the claim
// made: the temporaries, the marker it wrote, then the folder and each parent it created if
// they are empty, so that the file system is left as the command found it.
class OutputDir {
 public:
  OutputDir(std::string path, std::string flag, OutputKind kind, const std::vector<std::string>& names = {},
            const std::string& record = "");
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::string& path() const { return path_; }
  // PATH/name; `name` must pass the file-name rule (core/file_name.hpp): names from data are
  // checked where they are read, so a name failing here is a bug (std::logic_error)
  std::string file(std::string_view name) const;
  // the command succeeded: the folder stays
  void keep() { kept_ = true; }

 private:
  void make_folders();
  void take_lock();
  void check_contents(const std::vector<std::string>& names, const std::string& record) const;
  void mark();
  void release();  // what the destructor does: a refused claim takes back what it made too
  std::string path_, flag_;
  OutputKind kind_;
  int lock_ = -1;
  bool locked_ = false;
  std::vector<std::string> created_;  // the folders the claim made, outermost first
  bool marked_ = false;               // the claim wrote the marker
  bool kept_ = false;
};

// the marker's file name, for listings that skip it
inline constexpr std::string_view kMarkerName = ".swarmnav";

// One output file (calibrate's model, export's .glb). Checked when made: refuses (InputError
// naming `flag`) a path ending in '/', a folder, something other than a regular file, an
// existing file that `same_kind` does not recognise as `kind` (the command's own earlier
// output, e.g. "swarmnav transition model"), and a parent that is a file or cannot be written.
// write() creates the missing parents and writes atomically; if it fails, the parents it
// created go again.
class OutputFile {
 public:
  OutputFile(std::string path, const std::string& flag, const std::string& kind,
             const std::function<bool(const std::string&)>& same_kind);
  void write(std::string_view content) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace swarmnav
