// Faults while outputs are written and committed: a kill at every step of the commit, a writer
// that fails, a file damaged after it was written. Whatever happens, the destination holds the
// complete old set or the complete new one, and files the user put there survive.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <sstream>

#include "bodymodel/error.hpp"
#include "bodymodel/exporters/output_folder.hpp"
#include "bodymodel/exporters/outputs.hpp"
#include "bodymodel/pipeline.hpp"
#include "output_folder_support.hpp"

using namespace bodymodel;
namespace fs = std::filesystem;

namespace {

using Files = std::map<std::string, std::string>;  // relative path → bytes

std::string read(const fs::path& p) { return test::fileBytes(p); }
void put(const fs::path& p, const std::string& text) { test::putFile(p, text); }

Files filesIn(const fs::path& folder) {
  Files files;
  if (!fs::exists(folder)) return files;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) files[e.path().lexically_relative(folder).string()] = read(e.path());
  return files;
}

std::vector<std::string> besides(const fs::path& folder) { return test::entriesBeside(folder); }

std::optional<std::vector<std::string>> recorded(const fs::path& folder) { return test::recordedOutput(folder); }

// An earlier output (record.txt lists a.txt and stale.txt) with the user's notes beside its files.
void putOldSet(const fs::path& out) {
  put(out / "record.txt", "a.txt stale.txt");
  put(out / "a.txt", "old a");
  put(out / "stale.txt", "old, not written again");
  put(out / "notes.txt", "the user's");
  put(out / "letters/2026/march.txt", "the user's folder");
}

const Files kOldSet{{"record.txt", "a.txt stale.txt"},
                    {"a.txt", "old a"},
                    {"stale.txt", "old, not written again"},
                    {"notes.txt", "the user's"},
                    {"letters/2026/march.txt", "the user's folder"}};
const Files kNewSet{{"record.txt", "a.txt b.txt"},
                    {"a.txt", "new a"},
                    {"b.txt", "new b"},
                    {"notes.txt", "the user's"},
                    {"letters/2026/march.txt", "the user's folder"}};

// One run of the same command: stages the new set and commits it.
void commitNewSet(const fs::path& out, bool exchange, const std::function<void(std::string_view)>& onStep = {}) {
  OutputFolderOptions o;
  o.earlierOutput = recorded;
  o.exchange = exchange;
  o.onCommitStep = onStep;
  OutputFolder folder(out, o);
  put(folder.staging() / "a.txt", "new a");
  put(folder.staging() / "b.txt", "new b");
  put(folder.staging() / "record.txt", "a.txt b.txt");
  folder.commit("record.txt");
}

class OutputFaults : public ::testing::TestWithParam<bool> {  // the exchange (true) or the two renames
 protected:
  void SetUp() override {
    root_ = test::scratchPath("output_faults", std::to_string(counter_++));
    out_ = root_ / "out";
  }
  void TearDown() override { fs::remove_all(root_); }
  static inline int counter_ = 0;
  fs::path root_, out_;
};

}  // namespace

TEST_P(OutputFaults, TheCommitReplacesTheSetAndKeepsTheUsersFilesAsTheyWere) {
  putOldSet(out_);
  struct stat before {};
  ASSERT_EQ(::stat((out_ / "notes.txt").c_str(), &before), 0);
  ::chmod(out_.c_str(), 0750);
  std::vector<std::string> steps;
  commitNewSet(out_, GetParam(), [&](std::string_view s) { steps.emplace_back(s); });
  EXPECT_EQ(filesIn(out_), kNewSet);
  struct stat after {};
  ASSERT_EQ(::stat((out_ / "notes.txt").c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino) << "the user's file itself, not a copy";
  EXPECT_EQ(fs::status(out_).permissions(), fs::perms(0750)) << "the folder keeps its permissions";
  EXPECT_TRUE(besides(out_).empty());
  const std::vector<std::string> expected = GetParam() ? std::vector<std::string>{"staged", "linked", "synced", "exchanged", "removed"}
                                                       : std::vector<std::string>{"staged", "linked", "synced", "moved aside",
                                                                                  "moved in", "removed"};
  EXPECT_EQ(steps, expected);
}

// A kill -9 at each step of the commit: the destination holds the complete old set or the
// complete new one; the two-rename route, killed between its renames, has the old set put back
// by the next run. The next run removes every leftover.
TEST_P(OutputFaults, AKillAtEveryStepOfTheCommitLeavesTheOldOrTheNewSet) {
  const std::vector<std::string> steps = GetParam() ? std::vector<std::string>{"staged", "linked", "synced", "exchanged", "removed"}
                                                    : std::vector<std::string>{"staged", "linked", "synced", "moved aside",
                                                                               "moved in", "removed"};
  for (std::size_t k = 0; k < steps.size(); ++k) {
    SCOPED_TRACE("killed at '" + steps[k] + "'");
    fs::remove_all(root_);
    putOldSet(out_);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      commitNewSet(out_, GetParam(), [&](std::string_view s) {
        if (s == steps[k]) ::raise(SIGKILL);
      });
      ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    const bool newSetIn = k >= (GetParam() ? 3u : 4u);
    const bool between = !GetParam() && steps[k] == "moved aside";
    if (between)
      EXPECT_FALSE(fs::exists(out_)) << "the one moment of the two-rename route without a set in place";
    else
      EXPECT_EQ(filesIn(out_), newSetIn ? kNewSet : kOldSet);

    // The next run (here: one that stops before its commit) repairs and cleans up.
    {
      OutputFolderOptions o;
      o.earlierOutput = recorded;
      OutputFolder next(out_, o);
      EXPECT_EQ(besides(out_), std::vector<std::string>{next.staging().filename().string()});
    }
    EXPECT_EQ(filesIn(out_), newSetIn ? kNewSet : kOldSet);
    EXPECT_TRUE(besides(out_).empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Routes, OutputFaults, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& route) { return route.param ? "Exchange" : "TwoRenames"; });

TEST(OutputFolderCommit, ANewDestinationIsOneRenameAndAnEmptyOneIsExchanged) {
  const fs::path root = test::scratchPath("output_faults", "new");
  for (const bool exists : {false, true}) {
    if (exists) fs::create_directories(root / "out");
    OutputFolder folder(root / "out");
    put(folder.staging() / "a.txt", "new");
    folder.commit();
    EXPECT_EQ(filesIn(root / "out"), (Files{{"a.txt", "new"}}));
    EXPECT_TRUE(besides(root / "out").empty());
    fs::remove_all(root);
  }
}

namespace {

const BodyModel& sample() {
  static const BodyModel model = build(recipeFromInputs({fs::path(BODYMODEL_SOURCE_DIR) / "samples/albifrons/recipe.toml"}));
  return model;
}

// The message of the Io error writeOutputs throws with `options`, or "" when it wrote.
std::string writeFailure(const fs::path& out, const WriteOptions& options) {
  try {
    writeOutputs(sample(), out, options);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io) << e.what();
    return e.what();
  }
  return "";
}

}  // namespace

// A writer that fails, or a file damaged after it was written (what a third-party writer that
// does not report a short write leaves): an Io error naming the file at the destination, and
// the earlier output exactly as it was.
TEST(OutputFaultsWhileWriting, AFailedOrDamagedFileIsAnIoErrorAndLeavesTheOldOutput) {
  const fs::path root = test::scratchPath("output_faults", "writing");
  const fs::path out = root / "out";
  writeOutputs(sample(), out);
  put(out / "notes.txt", "the user's");
  const Files old = filesIn(out);

  WriteOptions failing;
  failing.afterEachWrite = [](const fs::path& file) {
    if (file.filename() == "print.3mf") throwIoError(file.string(), "injected failure");
  };
  const std::string failed = writeFailure(out, failing);
  EXPECT_NE(failed.find((out / "print.3mf").string() + ": injected failure"), std::string::npos) << failed;
  EXPECT_EQ(filesIn(out), old);
  EXPECT_TRUE(besides(out).empty());

  // Each damage: the file, and what the error must say.
  const std::vector<std::pair<std::string, std::function<void(const fs::path&)>>> damages{
      {"print.stl", [](const fs::path& f) { fs::resize_file(f, fs::file_size(f) - 50); }},
      {"print.3mf", [](const fs::path& f) { fs::resize_file(f, fs::file_size(f) / 2); }},
      {"low-15x6.obj", [](const fs::path& f) { fs::resize_file(f, fs::file_size(f) - 40); }},
      {"high-70x22.ply", [](const fs::path& f) { fs::resize_file(f, fs::file_size(f) - 1); }},
      {"high-70x22.off", [](const fs::path& f) { fs::resize_file(f, fs::file_size(f) - 30); }},
      {"low-15x6.bin", [](const fs::path& f) { fs::resize_file(f, 1000); }},
      {"surface.step", [](const fs::path& f) { fs::resize_file(f, fs::file_size(f) - 30); }},
      {"surface.igs", [](const fs::path& f) { fs::resize_file(f, fs::file_size(f) - 81); }},
      {"curves.json", [](const fs::path& f) { fs::resize_file(f, 10); }},
      {"manifest.json", [](const fs::path& f) { fs::resize_file(f, 10); }},
      {"high-70x22.stl", [](const fs::path& f) {  // same size, one coordinate changed
         std::fstream s(f, std::ios::in | std::ios::out | std::ios::binary);
         s.seekp(84 + 50 * 7 + 12);
         const float moved = 1e3f;
         s.write(reinterpret_cast<const char*>(&moved), 4);
       }},
  };
  for (const auto& [name, damage] : damages) {
    WriteOptions damaging;
    const std::function<void(const fs::path&)> hurt = damage;
    const std::string file = name;
    // The .bin is written with its .gltf: damage it once the .gltf is there.
    const std::string trigger = name == "low-15x6.bin" ? "low-15x6.gltf" : name;
    damaging.afterEachWrite = [hurt, file, trigger](const fs::path& written) {
      if (written.filename() == trigger) hurt(written.parent_path() / file);
    };
    const std::string message = writeFailure(out, damaging);
    EXPECT_NE(message.find((out / name).string() + ": the file as written is not what was meant"), std::string::npos)
        << name << ": " << message;
    EXPECT_EQ(filesIn(out), old) << name;
    EXPECT_TRUE(besides(out).empty()) << name;
  }
  fs::remove_all(root);
}
