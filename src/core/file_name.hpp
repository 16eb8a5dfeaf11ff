// the one rule for a file or folder name built from data (a world's, a sweep's or a variant's
// name, an algorithm read from a result file, a job id): the name must stay one plain entry of
// the folder it is written into (docs/reliability.md "Names")
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace swarmnav {

// the longest name taken from data; the project adds at most about 40 bytes around it
// ("snapshot-", ".png", a temporary's tag) and a file system's limit is 255
inline constexpr std::size_t kMaxNameBytes = 100;

// why `name` cannot name a file (empty, longer than `max_bytes`, '.' or '..' or any leading
// '.', a '/' or '\', a control, bidirectional or non-UTF-8 character), or nothing when it can
std::optional<std::string> file_name_problem(std::string_view name, std::size_t max_bytes = kMaxNameBytes);

}  // namespace swarmnav
