#include "cli/figures_output.hpp"

#include <cstdio>

#include "io/atomic_file.hpp"

namespace swarmnav::cli {

void write_figures(const std::string& dir, const std::string& flag, const std::vector<Figure>& figures) {
  std::vector<std::string> names;
  for (const Figure& f : figures) names.push_back(f.name);
  prepare_output_dir(dir, flag, names);
  std::vector<FileContent> files;
  for (const Figure& f : figures) files.push_back({dir + "/" + f.name, std::string(f.png.begin(), f.png.end())});
  write_files_atomic(files);
}

void print_figures(const std::string& dir, const std::vector<Figure>& figures) {
  std::printf("renders: %s/ (%zu PNG:", dir.c_str(), figures.size());
  for (const Figure& f : figures) std::printf(" %s", f.name.c_str());
  std::printf(")\n");
}

}  // namespace swarmnav::cli
