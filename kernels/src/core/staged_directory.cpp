#include "bpm/core/staged_directory.hpp"

#include <filesystem>
#include <system_error>

namespace bpm {

namespace fs = std::filesystem;

namespace {

// Moves the files under `from` to the same places under `to`; directories
// are merged, so an earlier run's directory of states is no obstacle.
void move_tree(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& entry : fs::directory_iterator(from)) {
    const fs::path target = to / entry.path().filename();
    if (entry.is_directory())
      move_tree(entry.path(), target);
    else
      fs::rename(entry.path(), target);  // replaces a file of that name at once
  }
}

}  // namespace

StagedDirectory::StagedDirectory(const std::string& out_dir)
    : out_dir_(out_dir), staging_((fs::path(out_dir) / ".staging").string()) {
  fs::remove_all(staging_);
  fs::create_directory(staging_);
}

StagedDirectory::~StagedDirectory() {
  std::error_code ec;  // a destructor does not throw; what stays is only the staging directory
  fs::remove_all(staging_, ec);
}

void StagedDirectory::publish() {
  move_tree(staging_, out_dir_);
  fs::remove_all(staging_);
}

}  // namespace bpm
