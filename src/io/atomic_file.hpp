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

// creates `dir` and its parents; throws InputError naming `flag` if it is a file, is
// unwritable, or holds one of `names` as something other than a regular file; removes the
// temporaries (NAME.tmp-XXXXXX) that a killed writer left in `dir` (one writer per folder)
void prepare_output_dir(const std::string& dir, const std::string& flag, const std::vector<std::string>& names = {});

}  // namespace swarmnav
