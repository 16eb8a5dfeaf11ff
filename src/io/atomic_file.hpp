// atomic output: a file is written to a temporary name beside it and renamed into place,
// so a reader (or a crash) sees the old file or the whole new one, never a part
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace swarmnav {

// throws std::runtime_error naming the path if any part fails (the temporary is removed)
void write_file_atomic(const std::string& path, std::string_view content);

// several files as one: every file is written to its temporary first, and only when all of
// them are whole are they renamed into place, in order (put the file readers look for last)
struct FileContent {
  std::string path;
  std::string content;
};
void write_files_atomic(const std::vector<FileContent>& files);

// a temporary's name: this prefix, its target's name (cut at 200 bytes) and '-' with mkstemp's
// six letters or digits; no name from data can start with '.' (core/file_name.hpp), so no user
// file and no result is ever taken for one
inline constexpr std::string_view kTemporaryPrefix = ".swarmnav-tmp-";
bool is_temporary_name(std::string_view name);
// removes the temporaries in `dir` (not below it) that a killed writer left there
void remove_temporaries(const std::string& dir);

}  // namespace swarmnav
