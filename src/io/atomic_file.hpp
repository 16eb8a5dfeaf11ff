// atomic output: a file is written to a temporary name beside it and renamed into place,
// so a reader (or a crash) sees the old file or the whole new one, never a part
#pragma once

#include <string>
#include <string_view>

namespace swarmnav {

// throws std::runtime_error naming the path if any part fails (the temporary is removed)
void write_file_atomic(const std::string& path, std::string_view content);

// creates `dir` and its parents; throws InputError naming `flag` if it is a file or unwritable
void prepare_output_dir(const std::string& dir, const std::string& flag);

}  // namespace swarmnav
