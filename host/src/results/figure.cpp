#include "results/figure.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>

namespace polywear {
namespace fs = std::filesystem;

namespace {
std::atomic<bool> warned_missing{false};

/** Runs `gnuplot script` in `dir` without a shell; true on success. **/
bool runGnuplot(const fs::path& dir, const std::string& script) {
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    // gnuplot's chatter (and its warnings about flat data) would mix into the progress display;
    // a failure still shows in the exit status.
    std::FILE* devnull = std::fopen("/dev/null", "w");
    if (devnull) ::dup2(fileno(devnull), STDOUT_FILENO);
    if (devnull) ::dup2(fileno(devnull), STDERR_FILENO);
    ::execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    if (!warned_missing.exchange(true))
      std::cerr
          << "polywear: warning: gnuplot not found; figure scripts are written but not rendered "
             "(install gnuplot-nox and run `polywear plot RESULTS_DIR`)\n";
    return false;
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}
}  // namespace

std::string gnuplotQuote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

Figure::Figure(std::string name, int width_px, int height_px)
    : name_(std::move(name)), width_(width_px), height_(height_px) {}

std::string Figure::addData(const std::string& suffix, const CsvTable& table) {
  const std::string file = name_ + "_" + suffix + ".dat";
  data_.push_back({file, table.dat()});
  return file;
}

bool Figure::render(const ResultsDir& dir) const {
  for (const auto& [file, content] : data_) dir.writeText("figures/" + file, content);
  auto scriptFor = [&](const std::string& output) {
    std::string script;
    script += "# Figure " + name_ + " written by polywear; redraw with: gnuplot " + name_ + ".gp\n";
    script += "set terminal pngcairo enhanced font 'Sans,11' size " + std::to_string(width_) + "," +
              std::to_string(height_) + "\n";
    script += "set output " + gnuplotQuote(output) + "\n";
    script += "set datafile commentschars '#'\nset key noautotitle\nset grid\n";
    script += script_;
    if (!script.empty() && script.back() != '\n') script += '\n';
    script += "unset output\n";
    return script;
  };
  dir.writeText("figures/" + name_ + ".gp", scriptFor(name_ + ".png"));
  // gnuplot writes the picture in place: let it write a hidden temporary and rename that,
  // so that an interrupted run never leaves a half-drawn figure under the figure's name.
  const std::string tag = ".tmp." + std::to_string(::getpid());
  const std::string tmp_png = "." + name_ + ".png" + tag, tmp_gp = "." + name_ + ".gp" + tag;
  dir.writeText("figures/" + tmp_gp, scriptFor(tmp_png));
  bool ok = runGnuplot(dir.figuresDir(), tmp_gp);
  std::error_code ec;
  fs::remove(dir.figuresDir() / tmp_gp, ec);
  if (ok) {
    dir.recordFile("figures/" + name_ + ".png");
    fs::rename(dir.figuresDir() / tmp_png, dir.figuresDir() / (name_ + ".png"), ec);
    ok = !ec;
  }
  fs::remove(dir.figuresDir() / tmp_png, ec);
  if (!ok && !warned_missing.load())
    std::cerr << "polywear: warning: gnuplot failed on "
              << (dir.figuresDir() / (name_ + ".gp")).string() << "\n";
  return ok;
}

int renderFigureScripts(const fs::path& figures_dir) {
  std::vector<fs::path> scripts;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(figures_dir, ec))
    if (e.path().extension() == ".gp") scripts.push_back(e.path());
  std::sort(scripts.begin(), scripts.end());
  int failed = 0;
  for (const fs::path& s : scripts)
    if (!runGnuplot(figures_dir, s.filename().string())) ++failed;
  return failed;
}

}  // namespace polywear
