#include "io/pose_trace_csv.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

#include "io/input_error.hpp"
#include "io/json_reader.hpp"
#include "io/results.hpp"

namespace swarmnav {

namespace {

constexpr const char* kColumns[] = {"rollout", "agent", "step", "time", "x", "y", "heading"};

// one row's fields, named in errors as "row N: column"
struct Row {
  std::vector<std::string_view> fields;
  std::string where;  // "row N"
  const std::string& source;

  [[noreturn]] void fail(int column, const std::string& message) const {
    throw InputError(source, where + ": " + kColumns[column], message);
  }
  std::string shown(int column) const {
    std::string s;
    for (char c : fields[column]) s += (c >= 0x20 && c < 0x7f) ? c : '?';
    return "'" + s + "'";
  }
  int integer(int column, int lo) const {
    const std::string_view f = fields[column];
    int v = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec == std::errc::result_out_of_range) fail(column, "out of range: " + shown(column));
    if (f.empty() || ec != std::errc() || end != f.data() + f.size()) fail(column, "not an integer: " + shown(column));
    if (v < lo) fail(column, "must be at least " + std::to_string(lo) + ", got " + std::to_string(v));
    return v;
  }
  double number(int column) const {
    const std::string_view f = fields[column];
    double v = 0.0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec == std::errc::result_out_of_range) fail(column, "out of range: " + shown(column));
    if (f.empty() || ec != std::errc() || end != f.data() + f.size()) fail(column, "not a number: " + shown(column));
    if (!std::isfinite(v)) fail(column, "not a finite number: " + shown(column));
    return v;
  }
};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

std::string pose_trace_csv(std::span<const PoseSample> trace) {
  std::string out = std::string(kPoseTraceHeader) + '\n';
  for (const PoseSample& p : trace)
    out += std::to_string(p.rollout) + ',' + std::to_string(p.agent + 1) + ',' + std::to_string(p.step) + ',' +
           format_number(p.time) + ',' + format_number(p.x) + ',' + format_number(p.y) + ',' + format_number(p.heading) + '\n';
  return out;
}

PoseTrace parse_pose_trace(std::string_view text, const std::string& source) {
  PoseTrace trace;
  int line_no = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    std::string_view line = text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
    start = end == std::string_view::npos ? text.size() : end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // a file saved on Windows
    if (line_no == 1) {
      if (line != kPoseTraceHeader)
        throw InputError(source, "header", "expected '" + std::string(kPoseTraceHeader) + "'");
      continue;
    }
    const std::string where = "row " + std::to_string(line_no);
    if (line.empty()) throw InputError(source, where, "empty line");
    const Row row{split(line), where, source};
    if (row.fields.size() != std::size(kColumns))
      throw InputError(source, where, "expected 7 fields, got " + std::to_string(row.fields.size()));
    PoseSample p;
    p.rollout = row.integer(0, 0);
    p.agent = row.integer(1, 1) - 1;
    p.step = row.integer(2, 0);
    p.time = row.number(3);
    p.x = row.number(4);
    p.y = row.number(5);
    p.heading = row.number(6);
    trace.push_back(p);
  }
  if (line_no == 0) throw InputError(source, "header", "the file is empty");
  return trace;
}

PoseTrace read_pose_trace(const std::string& path) { return parse_pose_trace(json_read::read_text(path), path); }

}  // namespace swarmnav
