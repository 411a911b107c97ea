#include "results/results_dir.h"

#include <charconv>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "core/errors.h"
#include "polywear/version.h"

namespace polywear {
namespace fs = std::filesystem;

CsvTable& CsvTable::add(std::string name, std::vector<double> values) {
  Column c;
  c.name = std::move(name);
  c.numbers = std::move(values);
  columns_.push_back(std::move(c));
  return *this;
}

CsvTable& CsvTable::addText(std::string name, std::vector<std::string> values) {
  Column c;
  c.name = std::move(name);
  c.text = std::move(values);
  c.is_text = true;
  columns_.push_back(std::move(c));
  return *this;
}

std::size_t CsvTable::rows() const {
  std::size_t n = 0;
  for (const Column& c : columns_) n = std::max(n, c.is_text ? c.text.size() : c.numbers.size());
  return n;
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  for (const Column& c : columns_)
    if (c.name == name && !c.is_text) return c.numbers;
  throw std::out_of_range("no numeric column '" + name + "'");
}

std::string CsvTable::render(const char* sep, bool comment_header) const {
  std::string out;
  if (comment_header) out += "# ";
  for (std::size_t j = 0; j < columns_.size(); ++j) {
    if (j) out += sep;
    out += columns_[j].name;
  }
  out += '\n';
  const std::size_t n = rows();
  char buf[64];
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < columns_.size(); ++j) {
      if (j) out += sep;
      const Column& c = columns_[j];
      if (c.is_text) {
        out += i < c.text.size() ? c.text[i] : "";
      } else if (i < c.numbers.size()) {
        // As printf's %.10g (the standard defines to_chars with a precision so), without
        // printf's locale and format parsing: a quarter of a short run went there.
        const auto r = std::to_chars(buf, buf + sizeof buf, c.numbers[i],
                                     std::chars_format::general, 10);
        out.append(buf, r.ptr);
      } else {
        out += comment_header ? "NaN" : "";
      }
    }
    out += '\n';
  }
  return out;
}

std::string CsvTable::csv() const {
  return render(",", false);
}
std::string CsvTable::dat() const {
  return render(" ", true);
}

namespace {

bool isTemporaryName(const std::string& name) {
  return name.size() > 1 && name[0] == '.' &&
         (name.find(".tmp.") != std::string::npos || name.rfind(".write-probe.", 0) == 0);
}

/** The files that make a folder an earlier polywear result: the manifest, or (from
versions that wrote none) resolved.json or summary.json. **/
bool holdsEarlierResult(const fs::path& root) {
  std::error_code ec;
  for (const char* name : {ResultsDir::kManifestName, "resolved.json", "summary.json"})
    if (fs::exists(root / name, ec)) return true;
  return false;
}

/** The pid the holder of the lock wrote into the lock file, or "unknown". The holder
writes it right after taking the lock, so a short wait covers a run that is starting
at the same instant. **/
std::string lockHolder(int fd) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    char buf[32] = {0};
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    if (n > 0) {
      std::string pid(buf, static_cast<std::size_t>(n));
      while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
      if (!pid.empty()) return pid;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return "unknown";
}

/** A relative path of the manifest that stays inside the folder. **/
bool isSafeRelative(const fs::path& p) {
  if (p.empty() || p.is_absolute()) return false;
  for (const fs::path& part : p)
    if (part == "..") return false;
  return true;
}

}  // namespace

ResultsDir::ResultsDir(fs::path root, Earlier earlier) : root_(std::move(root)) {
  std::error_code ec;
  const bool existed = fs::is_directory(root_, ec);
  // Everything that can refuse the folder is checked before anything is written to it.
  if (existed && fs::exists(root_ / kLockName, ec)) lockOrThrow(false);
  const bool had_result = existed && holdsEarlierResult(root_);
  if (had_result && earlier == Earlier::Refuse) {
    if (lock_fd_ >= 0) ::close(lock_fd_);
    lock_fd_ = -1;
    throw InputError("", {{root_.string(),
                           "holds the results of an earlier polywear run; give --resume to "
                           "continue it, --overwrite to remove its files first, or another "
                           "--out folder"}});
  }
  fs::create_directories(root_ / "figures", ec);
  if (ec) {
    if (lock_fd_ >= 0) ::close(lock_fd_);
    lock_fd_ = -1;
    throw InputError("", {{root_.string(), "cannot create the results folder: " + ec.message()}});
  }
  root_ = fs::weakly_canonical(root_, ec);
  if (lock_fd_ < 0) lockOrThrow(true);
  // The pid is only for the message of a run that finds the folder locked.
  const std::string pid = std::to_string(static_cast<long long>(::getpid())) + "\n";
  if (::ftruncate(lock_fd_, 0) == 0) {
    const ssize_t n = ::pwrite(lock_fd_, pid.data(), pid.size(), 0);
    (void)n;
  }
  // Probe: a folder that exists but cannot be written (or a full disk) must fail now,
  // not after hours of simulation.
  const fs::path probe = root_ / (".write-probe." + std::to_string(::getpid()));
  FILE* f = std::fopen(probe.c_str(), "w");
  bool ok = f != nullptr;
  int err = errno;
  if (f) {
    static const char block[4096] = {0};
    ok = std::fwrite(block, 1, sizeof block, f) == sizeof block;
    ok = (std::fflush(f) == 0) && ok;
    err = errno;
    ok = (std::fclose(f) == 0) && ok;
  }
  std::remove(probe.c_str());
  if (!ok) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw InputError("", {{root_.string(),
                           std::string("results folder is not writable: ") + std::strerror(err)}});
  }
  removeStaleTemporaries();
  if (had_result && earlier == Earlier::Overwrite) removeEarlierRun();
  if (had_result && earlier == Earlier::Continue && fs::exists(root_ / kManifestName, ec)) {
    const Json m = readJsonFile(root_ / kManifestName);
    if (m.contains("files") && m["files"].is_array())
      for (const Json& name : m["files"])
        if (name.is_string()) manifest_.insert(name.get<std::string>());
  }
}

ResultsDir::ResultsDir(const ResultsDir& parent, const std::string& subfolder)
    : root_(parent.root_ / subfolder),
      parent_(&parent),
      prefix_(fs::path(subfolder).lexically_normal().generic_string()) {
  if (!isSafeRelative(fs::path(prefix_)))
    throw std::invalid_argument("a results subfolder must stay inside its parent: " + subfolder);
  std::error_code ec;
  fs::create_directories(root_ / "figures", ec);
  if (ec)
    throw RunError("cannot create the results subfolder " + root_.string() + ": " + ec.message());
  removeStaleTemporaries();
}

ResultsDir::~ResultsDir() {
  // Closing the descriptor releases the lock; the lock file stays (removing it would
  // let a run that opened it just before lock a file no longer in the folder).
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void ResultsDir::lockOrThrow(bool create) {
  // flock: advisory, and released by the kernel when the process ends in any way, so a
  // killed run leaves a lock file that no longer locks anything.
  const fs::path file = root_ / kLockName;
  const int fd = ::open(file.c_str(), O_RDWR | O_CLOEXEC | (create ? O_CREAT : 0), 0644);
  if (fd < 0) {
    if (!create) return;  // unreadable: the write probe reports the folder
    throw InputError("", {{root_.string(), std::string("results folder is not writable: ") +
                                               std::strerror(errno)}});
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string holder = err == EWOULDBLOCK ? lockHolder(fd) : "";
    ::close(fd);
    if (err == EWOULDBLOCK)
      throw InputError("", {{root_.string(), "is in use by another polywear run (pid " + holder +
                                                 "); wait for it to end, or give another --out "
                                                 "folder"}});
    throw InputError("", {{root_.string(),
                           std::string("cannot lock the results folder: ") + std::strerror(err)}});
  }
  lock_fd_ = fd;
}

void ResultsDir::removeEarlierRun() {
  const fs::path manifest = root_ / kManifestName;
  std::error_code ec;
  if (!fs::exists(manifest, ec)) {
    std::cerr << "polywear: warning: " << root_.string()
              << " has no manifest.json (written by an older polywear): the earlier run's "
                 "files are replaced where this run writes the same names, the others are "
                 "left\n";
    return;
  }
  Json m;
  try {
    m = readJsonFile(manifest);
  } catch (const InputError& e) {
    throw InputError("", {{manifest.string(), std::string("--overwrite: cannot read the "
                                                          "manifest of the earlier run: ") +
                                                  e.what()}});
  }
  std::set<fs::path> dirs;
  if (m.contains("files") && m["files"].is_array())
    for (const Json& name : m["files"]) {
      if (!name.is_string()) continue;
      const fs::path rel = fs::path(name.get<std::string>()).lexically_normal();
      if (!isSafeRelative(rel)) continue;
      const fs::path p = root_ / rel;
      std::error_code ignored;
      if (fs::is_directory(fs::symlink_status(p, ignored))) continue;
      fs::remove(p, ignored);
      for (fs::path d = rel.parent_path(); !d.empty(); d = d.parent_path()) dirs.insert(d);
    }
  // Folders the earlier run's files were in go when nothing else is left in them, the
  // deepest first; figures/ is made again.
  for (auto it = dirs.rbegin(); it != dirs.rend(); ++it) {
    std::error_code ignored;
    if (fs::is_empty(root_ / *it, ignored)) fs::remove(root_ / *it, ignored);
  }
  fs::remove(manifest, ec);
  fs::create_directories(figuresDir(), ec);
}

void ResultsDir::recordFile(const std::string& relative) const {
  const fs::path rel = fs::path(relative).lexically_normal();
  if (isTemporaryName(rel.filename().string()) || rel == kManifestName) return;
  if (parent_) {
    parent_->recordFile(prefix_ + "/" + rel.generic_string());
    return;
  }
  const std::lock_guard<std::mutex> guard(manifest_mutex_);
  if (!manifest_.insert(rel.generic_string()).second) return;
  // Before the file itself: a run killed between the two leaves a name without a file,
  // never a file without a name.
  Json files = Json::array();
  for (const std::string& f : manifest_) files.push_back(f);
  writeFileAtomic(root_ / kManifestName,
                  dumpJson({{"about",
                             "the files polywear wrote in this folder; `polywear run "
                             "--out DIR --overwrite` removes exactly these"},
                            {"polywear_version", POLYWEAR_VERSION_STRING},
                            {"files", files}}));
}

void ResultsDir::removeStaleTemporaries() const {
  // Hidden ".NAME.tmp.*" files are writes a killed run did not finish (writeFileAtomic,
  // figures); they never replaced a result, so they are only clutter.
  for (const fs::path& dir : {root_, figuresDir(), checkpointDir()}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      std::error_code ignored;
      if (isTemporaryName(e.path().filename().string()) && e.is_regular_file(ignored))
        fs::remove(e.path(), ignored);
    }
  }
}

void ResultsDir::writeText(const std::string& relative, const std::string& content) const {
  const fs::path p = root_ / relative;
  recordFile(relative);
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  writeFileAtomic(p, content);
}

void ResultsDir::writeJson(const std::string& relative, const Json& value) const {
  writeText(relative, dumpJson(value));
}

void ResultsDir::writeCsv(const std::string& relative, const CsvTable& table) const {
  writeText(relative, table.csv());
}

}  // namespace polywear
