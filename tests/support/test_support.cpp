#include "support/test_support.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace polywear::test {
namespace fs = std::filesystem;

namespace {
std::string slurp(int fd) {
  std::string s;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) break;
    s.append(buf, static_cast<std::size_t>(n));
  }
  return s;
}
}  // namespace

CommandResult runProgram(const std::vector<std::string>& argv,
                         const std::map<std::string, std::string>& env, const fs::path& cwd) {
  // Output goes to files, not pipes, so that large outputs cannot dead-lock.
  TempDir io("io");
  const fs::path out_file = io / "stdout", err_file = io / "stderr";
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int o = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, STDOUT_FILENO);
    ::dup2(e, STDERR_FILENO);
    for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  CommandResult r;
  r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = readFile(out_file);
  r.err = readFile(err_file);
  return r;
}

CommandResult runPolywear(const std::vector<std::string>& args,
                          const std::map<std::string, std::string>& env, const fs::path& cwd) {
  std::vector<std::string> argv = {POLYWEAR_EXECUTABLE};
  argv.insert(argv.end(), args.begin(), args.end());
  if (cwd.empty()) {
    TempDir dir("cwd");
    return runProgram(argv, env, dir.path());
  }
  return runProgram(argv, env, cwd);
}

TempDir::TempDir(const std::string& tag) {
  static std::atomic<unsigned> counter{0};
  path_ = fs::path(POLYWEAR_TEST_BINARY_DIR) / "tmp" /
          (tag + "." + std::to_string(::getpid()) + "." + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  if (!std::getenv("POLYWEAR_KEEP_TEST_FILES")) fs::remove_all(path_, ec);
}

void writeFile(const fs::path& file, const std::string& text) {
  if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path sourceDir() {
  return POLYWEAR_TEST_SOURCE_DIR;
}
fs::path projectDir() {
  return POLYWEAR_PROJECT_SOURCE_DIR;
}
fs::path buildDir() {
  return POLYWEAR_PROJECT_BINARY_DIR;
}
fs::path modelsDir() {
  return fs::path(POLYWEAR_PROJECT_SOURCE_DIR) / "models";
}

}  // namespace polywear::test
