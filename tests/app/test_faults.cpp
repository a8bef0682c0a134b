// `bodymodel build` under faults, run as a user would: a disk that fills up (a small tmpfs, at
// many sizes) and a kill -9 at any moment. The destination always holds the complete old output
// or the complete new one; a full disk is exit 2 naming the destination and saying "No space
// left on device"; the next run cleans up what a killed one left.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/program_run.hpp"
#include "output_folder_support.hpp"

namespace fs = std::filesystem;

namespace {

using Files = std::map<std::string, std::string>;  // name → bytes

const std::string kRecipe = std::string(BODYMODEL_SOURCE_DIR) + "/samples/albifrons/recipe.toml";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Files filesIn(const fs::path& folder) {
  Files files;
  if (!fs::exists(folder)) return files;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.is_regular_file()) files[e.path().filename().string()] = read(e.path());
  return files;
}

// Every file but manifest.json (its timings differ from run to run), report.html without its
// table of those timings; the manifest must name bodymodel.
Files withoutManifest(Files files) {
  if (files.count("report.html")) files["report.html"] = bodymodel::test::reportWithoutTimings(files["report.html"]);
  if (files.count("manifest.json")) {
    const auto manifest = nlohmann::json::parse(files["manifest.json"], nullptr, false);
    EXPECT_FALSE(manifest.is_discarded()) << "a manifest that does not parse";
    if (!manifest.is_discarded()) {
      EXPECT_EQ(manifest["tool"].get<std::string>().rfind("bodymodel ", 0), 0u);
    }
  }
  files.erase("manifest.json");
  return files;
}

std::vector<std::string> besides(const fs::path& folder) { return bodymodel::test::entriesBeside(folder); }

// Reference outputs of the sample: the full build ("new") and an earlier one of OBJ files only ("old").
struct References {
  fs::path root = bodymodel::test::scratchPath("app", "fault_references");
  fs::path newSet = root / "new", oldSet = root / "old";
  Files newFiles, oldFiles;
  References() {
    EXPECT_EQ(bodymodel::test::runProgram("build " + kRecipe + " -o " + newSet.string() + " --quiet").status, 0);
    EXPECT_EQ(bodymodel::test::runProgram("build " + kRecipe + " -o " + oldSet.string() + " --quiet --formats obj").status, 0);
    newFiles = withoutManifest(filesIn(newSet));
    oldFiles = filesIn(oldSet);
  }
  ~References() { fs::remove_all(root); }
};

const References& references() {
  static const References r;
  return r;
}

// A tmpfs of `kib` KiB mounted at `at` for as long as it lives; mounted() is false where this
// process may not mount (no root, no CAP_SYS_ADMIN, a container that forbids it).
class SmallDisk {
 public:
  SmallDisk(const fs::path& at, int kib) : at_(at) {
    fs::create_directories(at_);
    mounted_ = std::system(("mount -t tmpfs -o size=" + std::to_string(kib) + "k tmpfs '" + at_.string() + "' 2>/dev/null").c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) std::system(("umount '" + at_.string() + "'").c_str());
  }
  bool mounted() const { return mounted_; }

 private:
  fs::path at_;
  bool mounted_ = false;
};

}  // namespace

TEST(BuildFaults, AFullDiskIsExit2NamingTheDestinationAndLeavesTheOldOutputAsItWas) {
  const fs::path mountPoint = bodymodel::test::scratchPath("app", "small_disk");
  if (!SmallDisk(mountPoint, 64).mounted()) GTEST_SKIP() << "mounting a tmpfs is not permitted here";
  const References& ref = references();
  const fs::path out = mountPoint / "out";
  int failed = 0, written = 0;
  // Sizes from far too small to just enough (the new set takes about 10.2 MB: report.html 2.5 MB
  // of it, correction.png 0.4 MB), with and without an earlier output (about 100 KB) in place.
  for (const bool withOld : {false, true}) {
    for (const int kib : {16, 150, 900, 2600, 4300, 5500, 6600, 7600, 8600, 9400, 10000, 11000, 12500}) {
      SCOPED_TRACE((withOld ? "over an earlier output, " : "") + std::to_string(kib) + " KiB");
      const SmallDisk disk(mountPoint, kib);
      ASSERT_TRUE(disk.mounted());
      if (withOld) {
        std::error_code ec;
        fs::copy(ref.oldSet, out, ec);
        if (ec) continue;  // the earlier output alone does not fit
      }
      const auto r = bodymodel::test::runProgram("build " + kRecipe + " -o " + out.string() + " --quiet");
      if (r.status == 0) {
        ++written;
        EXPECT_EQ(withoutManifest(filesIn(out)), ref.newFiles) << "exit 0 with files unlike the reference";
      } else {
        ++failed;
        EXPECT_EQ(r.status, 2) << r.out;
        EXPECT_NE(r.out.find("No space left on device"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find(out.string()), std::string::npos) << "the error names the destination\n" << r.out;
        if (withOld)
          EXPECT_EQ(filesIn(out), ref.oldFiles) << "the earlier output changed";
        else
          EXPECT_FALSE(fs::exists(out)) << "a failed build left a destination";
      }
      EXPECT_TRUE(besides(out).empty()) << "left beside the destination: " << besides(out).front();
    }
  }
  EXPECT_GE(failed, 14) << "the sizes no longer make the disk run full";
  EXPECT_GE(written, 2) << "the sizes no longer leave room for a build";
  std::printf("a full disk failed %d builds (exit 2, old output intact); %d had room and wrote the reference\n", failed, written);
  fs::remove_all(mountPoint);
}

// kill -9 at moments spread over a build (from its middle to past its end): the destination
// holds the earlier output or the new one, complete; the next run succeeds and leaves nothing
// beside it.
TEST(BuildFaults, AKillAtAnyMomentLeavesTheOldOrTheNewOutputAndTheNextRunCleansUp) {
  const References& ref = references();
  const fs::path root = bodymodel::test::scratchPath("app", "killed");
  const fs::path out = root / "out";
  fs::create_directories(root);
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(bodymodel::test::runProgram("build " + kRecipe + " -o " + (root / "timing").string() + " --quiet").status, 0);
  const double buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  fs::remove_all(root / "timing");

  constexpr int kKills = 8;
  int old = 0, fresh = 0;
  for (int k = 0; k < kKills; ++k) {
    const double delayMs = buildMs * (0.4 + 0.8 * k / (kKills - 1));
    SCOPED_TRACE("killed after " + std::to_string(static_cast<int>(delayMs)) + " ms of a " +
                 std::to_string(static_cast<int>(buildMs)) + " ms build");
    fs::remove_all(out);
    fs::copy(ref.oldSet, out);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::execl(BODYMODEL_BINARY_PATH, BODYMODEL_BINARY_PATH, "build", kRecipe.c_str(), "-o", out.c_str(), "--quiet",
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(delayMs));
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    const Files found = filesIn(out);
    if (found == ref.oldFiles) {
      ++old;
    } else {
      EXPECT_EQ(withoutManifest(found), ref.newFiles) << "neither the old nor the new output";
      ++fresh;
    }
    const auto next = bodymodel::test::runProgram("build " + kRecipe + " -o " + out.string() + " --quiet");
    EXPECT_EQ(next.status, 0) << next.out;
    EXPECT_EQ(withoutManifest(filesIn(out)), ref.newFiles);
    EXPECT_TRUE(besides(out).empty()) << "left beside the destination: " << besides(out).front();
  }
  EXPECT_GE(old, 1) << "no kill came before the commit";
  std::printf("kill -9 left the old output %d times, the new one %d times\n", old, fresh);
  RecordProperty("killed_before_the_commit", old);
  RecordProperty("killed_after_the_commit", fresh);
  fs::remove_all(root);
}
