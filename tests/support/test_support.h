/** @file Helpers shared by the tests: running the polywear program, temporary folders. **/
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace polywear::test {

struct CommandResult {
  int exit_status = -1;
  std::string out;
  std::string err;
};

/** Runs the polywear executable with `args` (no shell), with extra environment
variables, in folder `cwd` (default: a fresh temporary folder). **/
CommandResult runPolywear(const std::vector<std::string>& args,
                          const std::map<std::string, std::string>& env = {},
                          const std::filesystem::path& cwd = {});

/** Runs any program (argv[0] looked up in PATH). **/
CommandResult runProgram(const std::vector<std::string>& argv,
                         const std::map<std::string, std::string>& env = {},
                         const std::filesystem::path& cwd = {});

/** A fresh empty folder under the test binary folder, removed at exit of the test. **/
class TempDir {
 public:
  explicit TempDir(const std::string& tag = "tmp");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/** Writes text to a file (creating folders). **/
void writeFile(const std::filesystem::path& file, const std::string& text);
std::string readFile(const std::filesystem::path& file);

std::filesystem::path sourceDir();   ///< tests/ in the source tree
std::filesystem::path projectDir();  ///< the project source tree
std::filesystem::path buildDir();    ///< the project build tree
std::filesystem::path modelsDir();   ///< models/ in the source tree

}  // namespace polywear::test
