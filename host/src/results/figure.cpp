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

/** Starts `gnuplot script` in `dir` without a shell; the child's pid, or -1. **/
pid_t startGnuplot(const fs::path& dir, const std::string& script) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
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
  return pid;
}

/** Waits for a gnuplot started by startGnuplot; true on success. **/
bool finishGnuplot(pid_t pid) {
  if (pid < 0) return false;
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

/** Runs `gnuplot script` in `dir` without a shell; true on success. **/
bool runGnuplot(const fs::path& dir, const std::string& script) {
  return finishGnuplot(startGnuplot(dir, script));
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

Figure::Rendering Figure::start(const ResultsDir& dir) const {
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
  Rendering r;
  r.tmp_png = "." + name_ + ".png" + tag;
  r.tmp_gp = "." + name_ + ".gp" + tag;
  dir.writeText("figures/" + r.tmp_gp, scriptFor(r.tmp_png));
  r.pid = startGnuplot(dir.figuresDir(), r.tmp_gp);
  return r;
}

bool Figure::finish(const ResultsDir& dir, const Rendering& r) const {
  bool ok = finishGnuplot(r.pid);
  std::error_code ec;
  fs::remove(dir.figuresDir() / r.tmp_gp, ec);
  if (ok) {
    dir.recordFile("figures/" + name_ + ".png");
    fs::rename(dir.figuresDir() / r.tmp_png, dir.figuresDir() / (name_ + ".png"), ec);
    ok = !ec;
  }
  fs::remove(dir.figuresDir() / r.tmp_png, ec);
  if (!ok && !warned_missing.load())
    std::cerr << "polywear: warning: gnuplot failed on "
              << (dir.figuresDir() / (name_ + ".gp")).string() << "\n";
  return ok;
}

bool Figure::render(const ResultsDir& dir) const {
  return finish(dir, start(dir));
}

int renderFigures(const ResultsDir& dir, const std::vector<Figure>& figures) {
  // Each gnuplot is a process of its own: all of them draw at once.
  std::vector<Figure::Rendering> started;
  for (const Figure& f : figures) started.push_back(f.start(dir));
  int failed = 0;
  for (std::size_t i = 0; i < figures.size(); ++i)
    if (!figures[i].finish(dir, started[i])) ++failed;
  return failed;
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
