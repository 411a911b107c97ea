#include "results/results_dir.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "core/errors.h"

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
        std::snprintf(buf, sizeof buf, "%.10g", c.numbers[i]);
        out += buf;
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

ResultsDir::ResultsDir(fs::path root) : root_(std::move(root)) {
  std::error_code ec;
  fs::create_directories(root_ / "figures", ec);
  if (ec)
    throw InputError("", {{root_.string(), "cannot create the results folder: " + ec.message()}});
  root_ = fs::weakly_canonical(root_, ec);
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
  if (!ok)
    throw InputError("", {{root_.string(),
                           std::string("results folder is not writable: ") + std::strerror(err)}});
  removeStaleTemporaries();
}

void ResultsDir::removeStaleTemporaries() const {
  // Hidden ".NAME.tmp.*" files are writes a killed run did not finish (writeFileAtomic,
  // figures); they never replaced a result, so they are only clutter.
  for (const fs::path& dir : {root_, figuresDir(), checkpointDir()}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      const bool temporary =
          name.size() > 1 && name[0] == '.' &&
          (name.find(".tmp.") != std::string::npos || name.rfind(".write-probe.", 0) == 0);
      std::error_code ignored;
      if (temporary && e.is_regular_file(ignored)) fs::remove(e.path(), ignored);
    }
  }
}

void ResultsDir::writeText(const std::string& relative, const std::string& content) const {
  const fs::path p = root_ / relative;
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
