// A run that writes many files as it goes (the joint compression writes a
// state at every stress) writes them into a staging directory inside its
// output directory, and they are moved into place together once the run has
// succeeded. A run that stops on an error (an increment that did not
// converge, a refused parameter) leaves none of them behind: the staging
// directory is removed with whatever is in it (docs/build.md#how-the-executables-refuse-bad-input).
#pragma once
#include <string>

namespace bpm {

class StagedDirectory {
 public:
  // Stages for `out_dir`, which must exist; a staging directory left by a
  // killed run is removed first.
  explicit StagedDirectory(const std::string& out_dir);
  ~StagedDirectory();  // removes the staging directory and what is still in it
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  // Where the run writes what belongs in out_dir.
  const std::string& path() const { return staging_; }
  // Moves every staged file to the same place under out_dir, replacing a
  // file of that name, and removes the staging directory.
  void publish();

 private:
  std::string out_dir_, staging_;
};

}  // namespace bpm
