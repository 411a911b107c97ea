// A results folder that cannot be written stops `polywear run` with exit status 2 before
// any simulation starts: the probe in ResultsDir writes 4 KiB there first. Checked on a
// read-only folder, on a full file system (a small tmpfs filled up) and on a path that is
// a file. Mounting needs root (as in CI); elsewhere the read-only case uses permissions
// and the full case is skipped with the reason.
//
// A folder that holds an earlier result is refused (exit 2, not one byte changed) unless
// --resume or --overwrite is given; --overwrite removes exactly the files of the earlier
// run's manifest, also those of a run that was killed; a folder in use by a run is
// refused to a second one, which names the first one's pid. Regression guards of the
// results-folder contract (README, Guarantees).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <fstream>
#include <map>

#include "reliability_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

/** A tmpfs mounted for the life of the object. **/
class ScopedTmpfs {
 public:
  ScopedTmpfs(const fs::path& dir, const std::string& options) : dir_(dir) {
    fs::create_directories(dir_);
    mounted_ = ::geteuid() == 0 &&
               test::runProgram({"mount", "-t", "tmpfs", "-o", options, "tmpfs", dir_.string()})
                       .exit_status == 0;
  }
  ~ScopedTmpfs() {
    if (mounted_) test::runProgram({"umount", "-l", dir_.string()});
  }
  bool mounted() const { return mounted_; }
  bool remount(const std::string& options) const {
    return test::runProgram({"mount", "-o", "remount," + options, dir_.string()}).exit_status == 0;
  }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

class ResultsFolder : public ::testing::Test {
 protected:
  test::TempDir dir{"resfolder"};
  test::CommandResult run(const fs::path& out, const std::vector<std::string>& extra = {}) {
    return test::runExperimentFile(test::faultExperiment(2), dir.path(), out, extra);
  }
  /** Exit 2, the folder and the reason named, nothing written, nothing simulated. **/
  void expectRefusedBeforeWork(const test::CommandResult& r, const fs::path& out,
                               const std::string& reason) {
    EXPECT_EQ(r.exit_status, 2) << r.err;
    EXPECT_NE(r.err.find("polywear: error: " + out.string() + ": " + reason), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out / "resolved.json"));
    EXPECT_FALSE(fs::exists(out / "summary.json"));
    EXPECT_FALSE(fs::exists(out / "checkpoint"));
  }
};

TEST_F(ResultsFolder, ReadOnlyFolderIsRefusedBeforeAnyWork) {
  const fs::path out = dir / "readonly";
  ScopedTmpfs mount(out, "size=1m");
  std::string reason;
  if (mount.mounted()) {
    fs::create_directories(out / "figures");  // so that only the write probe can fail
    ASSERT_TRUE(mount.remount("ro"));
    reason = "results folder is not writable: Read-only file system";
  } else if (::geteuid() != 0) {
    fs::create_directories(out / "figures");
    fs::permissions(out, fs::perms::owner_read | fs::perms::owner_exec);
    reason = "results folder is not writable: Permission denied";
  } else {
    GTEST_SKIP()
        << "running as root without the right to mount a tmpfs: no way to make a read-only folder";
  }
  expectRefusedBeforeWork(run(out), out, reason);
  if (!mount.mounted()) fs::permissions(out, fs::perms::owner_all);
}

TEST_F(ResultsFolder, FullFileSystemIsRefusedBeforeAnyWork) {
  const fs::path out = dir / "full";
  ScopedTmpfs mount(out, "size=64k");
  if (!mount.mounted()) GTEST_SKIP() << "filling a file system needs a tmpfs mount (root)";
  fs::create_directories(out / "figures");
  {
    std::ofstream filler(out / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    for (int i = 0; i < 64 && filler; ++i)
      filler.write(block.data(), static_cast<std::streamsize>(block.size()));
  }
  ASSERT_LT(fs::space(out).available, 4096u) << "the tmpfs did not fill up";
  expectRefusedBeforeWork(run(out), out, "results folder is not writable: No space left on device");
}

TEST_F(ResultsFolder, PathThatIsAFileIsRefusedBeforeAnyWork) {
  const fs::path out = dir / "a_file";
  test::writeFile(out, "not a folder\n");
  auto r = run(out);
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_NE(r.err.find(out.string() + ": cannot create the results folder"), std::string::npos)
      << r.err;
  EXPECT_EQ(test::readFile(out), "not a folder\n");
}

/** Every file below `dir` with its contents: a folder nothing was written to compares
equal before and after. **/
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[fs::relative(e.path(), dir).generic_string()] = test::readFile(e.path());
    else
      files[fs::relative(e.path(), dir).generic_string() + "/"] = "";
  return files;
}

std::vector<std::string> manifestFiles(const fs::path& out) {
  std::vector<std::string> names;
  const Json manifest = readJsonFile(out / "manifest.json");
  for (const Json& n : manifest.at("files")) names.push_back(n.get<std::string>());
  return names;
}

/** A fault-fixture evolution whose wear fixture pauses in `iteration` while `marker`
exists (it writes `marker`.reached when it gets there). **/
Json pausingExperiment(int iterations, int iteration, const fs::path& marker) {
  Json ex = test::faultExperiment(iterations);
  ex["wear"]["params"] = {{"mode", "pause"},
                          {"from_iteration", iteration},
                          {"after_calls", 50},
                          {"pause_file", marker.string()}};
  return ex;
}

std::vector<std::string> runArgs(const fs::path& experiment, const fs::path& out,
                                 std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {
      "run",           experiment.string(),    "--out", out.string(), "--quiet",
      "--plugin-path", test::faultFixtureDir()};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

TEST_F(ResultsFolder, EarlierResultIsRefusedWithoutResumeOrOverwrite) {
  const fs::path out = dir / "earlier";
  ASSERT_EQ(run(out).exit_status, 0);
  test::writeFile(out / "my_notes.txt", "mine\n");
  const auto before = snapshot(out);
  const auto r = run(out);
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_NE(r.err.find("polywear: error: " + out.string() +
                       ": holds the results of an earlier polywear run; give --resume"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(snapshot(out), before);  // nothing written, nothing removed
  // Both at once is a contradiction, refused by the command line.
  const auto both = run(out, {"--resume", "--overwrite"});
  EXPECT_EQ(both.exit_status, 2) << both.err;
  EXPECT_EQ(snapshot(out), before);
}

TEST_F(ResultsFolder, OverwriteRemovesOnlyTheFilesOfTheEarlierRun) {
  const fs::path out = dir / "overwritten";
  ASSERT_EQ(run(out).exit_status, 0);
  ASSERT_TRUE(fs::exists(out / "checkpoint" / "iteration_00002.json"));
  ASSERT_TRUE(fs::exists(out / "oor_orders.csv"));
  const auto listed = manifestFiles(out);
  for (const char* f :
       {"resolved.json", "summary.json", "oor_orders.csv", "checkpoint/iteration_00002.json",
        "figures/roughness_levels.png", "figures/roughness_levels.gp"})
    EXPECT_NE(std::find(listed.begin(), listed.end(), f), listed.end()) << f;
  for (const std::string& f : listed) EXPECT_TRUE(fs::exists(out / f)) << f;
  test::writeFile(out / "my_notes.txt", "mine\n");
  test::writeFile(out / "checkpoint" / "my_copy.json", "{}\n");

  // A profile check into the evolution's folder: afterwards only its own files and the
  // user's are there.
  const fs::path experiment = test::modelsDir() / "experiments" / "profile_check_manchester.json";
  const auto r = test::runPolywear(runArgs(experiment, out, {"--overwrite"}), {}, dir.path());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(readJsonFile(out / "summary.json")["type"], "profile_check");
  for (const char* gone : {"oor_orders.csv", "oor_vs_angle.csv", "wear_vs_angle.csv",
                           "checkpoint/iteration_00000.json", "checkpoint/iteration_00002.json",
                           "figures/roughness_levels.png", "figures/oor_polar.gp"})
    EXPECT_FALSE(fs::exists(out / gone)) << gone;
  EXPECT_EQ(test::readFile(out / "my_notes.txt"), "mine\n");
  EXPECT_EQ(test::readFile(out / "checkpoint" / "my_copy.json"), "{}\n");
  const auto now = manifestFiles(out);
  EXPECT_NE(std::find(now.begin(), now.end(), "profile_check.csv"), now.end());
  for (const std::string& f : now) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
    EXPECT_EQ(f.rfind("checkpoint/", 0), std::string::npos) << f;
  }
}

TEST_F(ResultsFolder, OverwriteRemovesTheFilesOfAKilledRun) {
  const fs::path out = dir / "killed";
  const fs::path marker = dir / "pause";
  test::writeFile(dir / "pausing.json", pausingExperiment(3, 2, marker).dump(2));
  test::writeFile(marker, "pause\n");
  test::BackgroundRun bg = test::startPolywear(runArgs(dir / "pausing.json", out), dir.path());
  const bool reached = test::waitForFile(marker.string() + ".reached", 300.0);
  ::kill(bg.pid, SIGKILL);
  EXPECT_EQ(bg.wait(), 128 + SIGKILL);
  ASSERT_TRUE(reached) << test::readFile(bg.err_file);
  fs::remove(marker);
  ASSERT_TRUE(fs::exists(out / "checkpoint" / "iteration_00001.json"));
  for (const std::string& f : manifestFiles(out)) EXPECT_TRUE(fs::exists(out / f)) << f;

  const fs::path experiment = test::modelsDir() / "experiments" / "profile_check_manchester.json";
  const auto r = test::runPolywear(runArgs(experiment, out, {"--overwrite"}), {}, dir.path());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "checkpoint"));
  EXPECT_FALSE(fs::exists(out / "oor_orders.csv"));
  EXPECT_EQ(readJsonFile(out / "summary.json")["type"], "profile_check");
}

TEST_F(ResultsFolder, FolderInUseIsRefusedToASecondRunNamingThePid) {
  const fs::path out = dir / "in_use";
  const fs::path marker = dir / "pause";
  test::writeFile(dir / "pausing.json", pausingExperiment(2, 1, marker).dump(2));
  test::writeFile(marker, "pause\n");
  test::BackgroundRun bg = test::startPolywear(runArgs(dir / "pausing.json", out), dir.path());
  const pid_t first = bg.pid;
  ASSERT_TRUE(test::waitForFile(marker.string() + ".reached", 300.0))
      << test::readFile(bg.err_file);
  const auto before = snapshot(out);
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, {"--resume"}, {"--overwrite"}}) {
    const auto r = test::runPolywear(runArgs(dir / "pausing.json", out, extra), {}, dir.path());
    EXPECT_EQ(r.exit_status, 2) << r.err;
    EXPECT_NE(r.err.find(out.string() + ": is in use by another polywear run (pid " +
                         std::to_string(first) + ")"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(snapshot(out), before);
  }
  fs::remove(marker);
  EXPECT_EQ(bg.wait(), 0) << test::readFile(bg.err_file);
  EXPECT_EQ(readJsonFile(out / "summary.json")["status"], "done");
}

}  // namespace
}  // namespace polywear
