#include "io/output_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/field_error.hpp"
#include "core/file_name.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/json_reader.hpp"

namespace swarmnav {

namespace fs = std::filesystem;

namespace {

std::string_view kind_name(OutputKind kind) {
  switch (kind) {
    case OutputKind::run: return "run";
    case OutputKind::sweep: return "sweep";
    case OutputKind::renders: return "renders";
    case OutputKind::tune: return "tune";
  }
  return "?";
}

std::string marker_text(OutputKind kind) { return "swarmnav " + std::string(kind_name(kind)) + "\n"; }

std::string in_quotes(const std::string& path) { return "'" + path + "'"; }

// the folders to make for `path`, outermost first (none when it exists)
std::vector<fs::path> missing_folders(const fs::path& path) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = path; !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) {
    missing.insert(missing.begin(), p);
    if (p == p.parent_path()) break;
  }
  return missing;
}

// everything in `dir` except the project's own leftovers (marker, temporaries)
bool holds_user_entries(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name != kMarkerName && !is_temporary_name(name)) return true;
  }
  return false;
}

}  // namespace

// the claim, stage by stage (each refusal takes back what the stages before it made):
// make_folders: path ⇒ the missing folders made, recorded in created_
// take_lock: the folder ⇒ an exclusive flock held in lock_, or a refusal
// check_contents: the folder's entries, its marker ⇒ a refusal, or nothing
// mark: ⇒ stale temporaries gone, the marker written (marked_)
OutputDir::OutputDir(std::string path, std::string flag, OutputKind kind, const std::vector<std::string>& names,
                     const std::string& record)
    : path_(fs::path(path).lexically_normal().string()), flag_(std::move(flag)), kind_(kind) {
  while (path_.size() > 1 && path_.back() == '/') path_.pop_back();
  std::error_code ec;
  if (path_.empty()) throw InputError(flag_, "", "must not be empty");
  if (fs::exists(path_, ec) && !fs::is_directory(path_, ec))
    throw InputError(flag_, "", in_quotes(path_) + " exists and is not a directory");
  try {
    make_folders();
    take_lock();
    check_contents(names, record);
    mark();
  } catch (...) {
    release();
    throw;
  }
}

void OutputDir::make_folders() {
  // made one by one, so that a failure later can take back exactly these; '..' taken by its
  // text (as a shell's cd does), so that "x/../out" makes no folder x on its way
  for (const fs::path& p : missing_folders(path_)) {
    if (::mkdir(p.c_str(), 0755) != 0 && errno != EEXIST)
      throw InputError(flag_, "", "cannot create " + in_quotes(path_) + ": " + std::strerror(errno));
    created_.push_back(p.string());
  }
}

void OutputDir::take_lock() {
  lock_ = ::open(path_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_ < 0) throw InputError(flag_, "", "cannot open " + in_quotes(path_) + ": " + std::strerror(errno));
  if (::flock(lock_, LOCK_EX | LOCK_NB) != 0)
    throw InputError(
        flag_, "",
        in_quotes(path_) + " is being written by another swarmnav process: wait for it, or use another " + flag_);
  locked_ = true;
}

void OutputDir::check_contents(const std::vector<std::string>& names, const std::string& record) const {
  std::error_code ec;
  const auto refuse = [&](const std::string& message) { throw InputError(flag_, "", message); };
  if (::access(path_.c_str(), W_OK) != 0) refuse(in_quotes(path_) + " is not writable");
  for (const std::string& name : names) {
    const fs::path target = fs::path(path_) / name;
    if (fs::exists(fs::symlink_status(target, ec)) && !fs::is_regular_file(fs::symlink_status(target, ec)))
      refuse(in_quotes(target.string()) + " exists and is not a regular file");
  }
  const fs::path marker = fs::path(path_) / kMarkerName;
  if (fs::exists(fs::symlink_status(marker, ec))) {
    std::string text;
    if (fs::is_regular_file(fs::symlink_status(marker, ec))) {
      try {
        text = json_read::read_text(marker.string());
      } catch (const InputError&) {
      }
    }
    if (text == marker_text(kind_)) return;
    const std::string found = text.starts_with("swarmnav ") ? text.substr(9, text.find('\n') - 9) : "unknown";
    refuse(in_quotes(path_) + " is a swarmnav " + printable(found) + " folder, not a " + std::string(kind_name(kind_)) +
           " folder: use another " + flag_);
  }
  if (holds_user_entries(path_) && (record.empty() || !fs::is_regular_file(fs::path(path_) / record, ec)))
    refuse(in_quotes(path_) + " is not empty and holds no " + std::string(kMarkerName) +
           " marker, so swarmnav did not make it: use a new or empty folder as " + flag_);
}

void OutputDir::mark() {
  // a writer killed between staging and rename (SIGKILL cannot be caught) left its
  // temporaries: they were never results, and a resumed run must not carry them
  remove_temporaries(path_);
  const fs::path marker = fs::path(path_) / kMarkerName;
  std::error_code ec;
  if (fs::exists(fs::symlink_status(marker, ec))) return;
  try {
    write_file_atomic(marker.string(), marker_text(kind_));
  } catch (const std::exception& e) {
    throw InputError(flag_, "", std::string("cannot write the marker: ") + e.what());
  }
  marked_ = true;
}

OutputDir::~OutputDir() { release(); }

void OutputDir::release() {
  if (!kept_) {
    std::error_code ec;
    if (locked_) remove_temporaries(path_);  // never another writer's: only under our lock
    if (marked_) fs::remove(fs::path(path_) / kMarkerName, ec);
    marked_ = false;
    // innermost first; a folder something else was put into stays
    for (auto it = created_.rbegin(); it != created_.rend(); ++it)
      if (::rmdir(it->c_str()) != 0) break;
    created_.clear();
  }
  if (lock_ >= 0) ::close(lock_);
  lock_ = -1;
  locked_ = false;
}

std::string OutputDir::file(std::string_view name) const {
  if (auto why = file_name_problem(name, 255))
    throw std::logic_error("output file name '" + printable(name) + "': " + *why);
  return (fs::path(path_) / name).string();
}

OutputFile::OutputFile(std::string path, const std::string& flag, const std::string& kind,
                       const std::function<bool(const std::string&)>& same_kind)
    : path_(std::move(path)) {
  std::error_code ec;
  const auto refuse = [&](const std::string& message) { throw InputError(flag, "", message); };
  if (path_.empty()) refuse("must not be empty");
  if (path_.back() == '/' || fs::is_directory(path_, ec))
    refuse(in_quotes(path_) + " names a folder; give a file name");
  path_ = fs::path(path_).lexically_normal().string();
  const auto status = fs::symlink_status(path_, ec);
  if (fs::exists(status)) {
    if (!fs::is_regular_file(status)) refuse(in_quotes(path_) + " exists and is not a regular file");
    if (!same_kind(path_)) refuse(in_quotes(path_) + " is not a " + kind + "; remove it or choose another " + flag);
  }
  if (auto why = file_name_problem(fs::path(path_).filename().string(), 200))
    refuse(in_quotes(path_) + ": the file name " + *why);
  // the nearest existing ancestor must be a folder we may write into
  fs::path dir = fs::path(path_).parent_path();
  while (!dir.empty() && !fs::exists(dir, ec) && dir.parent_path() != dir) dir = dir.parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec)) refuse(in_quotes(dir.string()) + " is not a directory");
  if (::access(dir.c_str(), W_OK) != 0) refuse(in_quotes(dir.string()) + " is not writable");
}

void OutputFile::write(std::string_view content) const {
  const fs::path parent = fs::path(path_).parent_path();
  std::vector<fs::path> made = parent.empty() ? std::vector<fs::path>{} : missing_folders(parent);
  const auto take_back = [&] {
    for (auto it = made.rbegin(); it != made.rend(); ++it)
      if (::rmdir(it->c_str()) != 0) break;
  };
  for (std::size_t i = 0; i < made.size(); ++i)
    if (::mkdir(made[i].c_str(), 0755) != 0) {
      const std::string what = made[i].string() + ": cannot create the folder: " + std::strerror(errno);
      made.resize(i);
      take_back();
      throw std::runtime_error(what);
    }
  try {
    write_file_atomic(path_, content);
  } catch (...) {
    take_back();
    throw;
  }
}

}  // namespace swarmnav
