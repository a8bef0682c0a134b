// The output folder is the user's: what OutputFolder refuses, what it replaces, and that it
// never deletes a file it did not write or touches an input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "bodymodel/error.hpp"
#include "bodymodel/exporters/output_folder.hpp"
#include "output_folder_support.hpp"

using namespace bodymodel;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) { return test::fileBytes(p); }
void put(const fs::path& p, const std::string& text) { test::putFile(p, text); }

std::string refusal(const fs::path& destination, const OutputFolderOptions& options = {}) {
  try {
    OutputFolder folder(destination, options);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    return e.what();
  }
  return "accepted";
}

// Recognises a folder as an earlier output when it holds "record.txt"; its files are listed there.
std::optional<std::vector<std::string>> recorded(const fs::path& folder) { return test::recordedOutput(folder); }

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override { root_ = test::scratchPath("output_folder", ::testing::UnitTest::GetInstance()->current_test_info()->name()); }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

}  // namespace

TEST_F(OutputFolderTest, ANewFolderGetsTheFilesInOneStep) {
  OutputFolder folder(root_ / "out");
  put(folder.staging() / "a.txt", "new");
  EXPECT_FALSE(fs::exists(root_ / "out"));
  folder.commit();
  EXPECT_EQ(read(root_ / "out/a.txt"), "new");
  EXPECT_FALSE(fs::exists(folder.staging()));
}

TEST_F(OutputFolderTest, AnUncommittedFolderLeavesTheDestinationAsItWas) {
  put(root_ / "out/record.txt", "a.txt");
  put(root_ / "out/a.txt", "old");
  OutputFolderOptions o;
  o.earlierOutput = recorded;
  {
    OutputFolder folder(root_ / "out", o);
    put(folder.staging() / "a.txt", "new");
  }  // no commit: a failed run
  EXPECT_EQ(read(root_ / "out/a.txt"), "old");
  for (const auto& e : fs::directory_iterator(root_)) EXPECT_EQ(e.path().filename(), "out") << "left behind: " << e.path();
}

TEST_F(OutputFolderTest, AFileAnInputTheCurrentFolderAndAForeignFolderAreRefused) {
  put(root_ / "file.txt", "mine");
  EXPECT_NE(refusal(root_ / "file.txt").find("is a file, not a folder"), std::string::npos);
  EXPECT_EQ(read(root_ / "file.txt"), "mine");

  put(root_ / "cast1/session.txt", "points");
  OutputFolderOptions withInput;
  withInput.inputs = {root_ / "cast1/session.txt"};
  withInput.force = true;  // not even with --force
  const std::string holds = refusal(root_ / "cast1", withInput);
  EXPECT_NE(holds.find("holds the input " + (root_ / "cast1/session.txt").string()), std::string::npos) << holds;
  EXPECT_NE(refusal(root_, withInput).find("holds the input"), std::string::npos) << "a folder above the input";
  EXPECT_EQ(read(root_ / "cast1/session.txt"), "points");

  const fs::path here = fs::current_path();
  fs::current_path(root_ / "cast1");
  const std::string dot = refusal(".");
  const std::string up = refusal("..");
  fs::current_path(here);
  EXPECT_NE(dot.find("is the current folder or holds it"), std::string::npos) << dot;
  EXPECT_NE(up.find("is the current folder or holds it"), std::string::npos) << up;

  put(root_ / "notes/todo.txt", "call the lab");
  EXPECT_NE(refusal(root_ / "notes").find("is not empty and is no earlier bodymodel output"), std::string::npos);
  EXPECT_EQ(read(root_ / "notes/todo.txt"), "call the lab");
}

TEST_F(OutputFolderTest, ForceWritesIntoAForeignFolderAndKeepsItsFiles) {
  put(root_ / "notes/todo.txt", "call the lab");
  OutputFolderOptions o;
  o.force = true;
  OutputFolder folder(root_ / "notes", o);
  put(folder.staging() / "a.txt", "new");
  folder.commit();
  EXPECT_EQ(read(root_ / "notes/a.txt"), "new");
  EXPECT_EQ(read(root_ / "notes/todo.txt"), "call the lab");
}

TEST_F(OutputFolderTest, AnEarlierOutputIsReplacedFileByFileKeepingWhatTheUserAdded) {
  put(root_ / "out/record.txt", "a.txt stale.txt");
  put(root_ / "out/a.txt", "old");
  put(root_ / "out/stale.txt", "old, not written again");
  put(root_ / "out/notes.txt", "the user's");
  OutputFolderOptions o;
  o.earlierOutput = recorded;
  OutputFolder folder(root_ / "out", o);
  put(folder.staging() / "a.txt", "new");
  put(folder.staging() / "record.txt", "a.txt");
  folder.commit("record.txt");
  EXPECT_EQ(read(root_ / "out/a.txt"), "new");
  EXPECT_EQ(read(root_ / "out/record.txt"), "a.txt");
  EXPECT_FALSE(fs::exists(root_ / "out/stale.txt"));
  EXPECT_EQ(read(root_ / "out/notes.txt"), "the user's");
  EXPECT_FALSE(fs::exists(folder.staging()));
}

TEST_F(OutputFolderTest, AnEmptyFolderIsUsedAsItIs) {
  fs::create_directories(root_ / "empty");
  OutputFolder folder(root_ / "empty");
  put(folder.staging() / "a.txt", "new");
  folder.commit();
  EXPECT_EQ(read(root_ / "empty/a.txt"), "new");
}

// A killed run leaves its staging folder behind; the next run into the same folder removes it,
// and leaves alone the staging folder of a run that is still going.
TEST_F(OutputFolderTest, StagingFoldersOfKilledRunsAreRemoved) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // its pid now names no process
  const fs::path dead = root_ / (".out.partial-" + std::to_string(child));
  const fs::path oldStyle = root_ / (".out.old-" + std::to_string(child));
  const fs::path alive = root_ / (".out.partial-" + std::to_string(::getppid()));
  const fs::path otherFolder = root_ / (".notes.partial-" + std::to_string(child));
  for (const fs::path& p : {dead, oldStyle, alive, otherFolder}) put(p / "print.stl", "half written");
  fs::create_directories(root_ / "out");  // in place, so the old set aside is not put back
  OutputFolder folder(root_ / "out");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_FALSE(fs::exists(oldStyle));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(otherFolder)) << "another destination's staging folder is not ours to remove";
}

// Names that only look like a staging folder are left alone, whatever follows the tag.
TEST_F(OutputFolderTest, StrayNamesBesideTheFolderAreNeitherErrorsNorRemoved) {
  const fs::path longNumber = root_ / ".out.partial-99999999999999999999999";
  const fs::path word = root_ / ".out.partial-abc";
  for (const fs::path& p : {longNumber, word}) put(p / "x", "kept");
  EXPECT_NO_THROW({ OutputFolder folder(root_ / "out"); });
  EXPECT_TRUE(fs::exists(longNumber));
  EXPECT_TRUE(fs::exists(word));
}
