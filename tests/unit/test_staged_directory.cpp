// A run's staged outputs (bpm/core/staged_directory.hpp): published, they land at
// the same places under the output directory, replacing files of the same
// names and merging into its directories; not published, none of them stays.
#include "bpm/core/staged_directory.hpp"

#include "cli_test_helpers.hpp"

namespace {

using cli_test::listing;
using cli_test::read_text;
using cli_test::TempDir;
using cli_test::write_text;

TEST(StagedDirectory, PublishedFilesReplaceAndMerge) {
  TempDir out;
  fs::create_directories(out.path / "states");
  write_text(out.path / "log", "the job's log");
  write_text(out.path / "result.json", "an earlier run's");
  write_text(out.path / "states" / "1MPa.bin", "an earlier run's");
  {
    bpm::StagedDirectory staged(out.path.string());
    const fs::path s = staged.path();
    fs::create_directories(s / "states" / "intact");
    write_text(s / "result.json", "new");
    write_text(s / "states" / "1MPa.bin", "new 1");
    write_text(s / "states" / "intact" / "1MPa.bin", "new intact");
    EXPECT_EQ(read_text(out.path / "result.json"), "an earlier run's");  // nothing moves before
    staged.publish();
  }
  EXPECT_EQ(read_text(out.path / "result.json"), "new");
  EXPECT_EQ(read_text(out.path / "states" / "1MPa.bin"), "new 1");
  EXPECT_EQ(read_text(out.path / "states" / "intact" / "1MPa.bin"), "new intact");
  EXPECT_EQ(read_text(out.path / "log"), "the job's log");
  EXPECT_FALSE(fs::exists(out.path / ".staging"));
}

TEST(StagedDirectory, UnpublishedFilesAreRemoved) {
  TempDir out;
  write_text(out.path / "log", "the job's log");
  fs::create_directories(out.path / ".staging" / "old");  // left by a killed run
  write_text(out.path / ".staging" / "old" / "x.bin", "stale");
  {
    bpm::StagedDirectory staged(out.path.string());
    EXPECT_FALSE(fs::exists(fs::path(staged.path()) / "old"));  // the stale staging is gone
    fs::create_directories(fs::path(staged.path()) / "states");
    write_text(fs::path(staged.path()) / "states" / "5MPa.bin", "written before a failure");
  }
  EXPECT_EQ(listing(out.path), std::set<std::string>{"log"});  // no .staging, no states
  EXPECT_EQ(read_text(out.path / "log"), "the job's log");
}

}  // namespace
