#include "cli/figures_output.hpp"

#include <cstdio>
#include <filesystem>

#include "io/atomic_file.hpp"
#include "io/output_dir.hpp"
#include "io/results.hpp"

namespace swarmnav::cli {

void write_figures(OutputDir& dir, const std::vector<Figure>& figures) {
  std::vector<FileContent> files;
  for (const Figure& f : figures) files.push_back({dir.file(f.name), std::string(f.png.begin(), f.png.end())});
  write_files_atomic(files);
  dir.keep();
}

void refuse_trace_of_another_world(const WorldDef& world, const PoseTrace& trace, const std::string& file) {
  const std::filesystem::path record = std::filesystem::path(file).parent_path() / "validation.json";
  std::error_code ec;
  if (std::filesystem::exists(record, ec)) refuse_foreign_results(record.string(), world);
  refuse_off_arena(world, trace, file);
}

void print_figures(const std::string& dir, const std::vector<Figure>& figures) {
  std::printf("renders: %s/ (%zu PNG:", dir.c_str(), figures.size());
  for (const Figure& f : figures) std::printf(" %s", f.name.c_str());
  std::printf(")\n");
}

}  // namespace swarmnav::cli
