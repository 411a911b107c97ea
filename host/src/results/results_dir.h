/** @file
The results folder (docs/ARCHITECTURE.md §5): resolved.json, summary.json, tidy CSV
tables with units in the column names, figures/ and checkpoint/. Every file is written
atomically; manifest.json lists every file polywear wrote here, so that a later run can
remove exactly those (--overwrite); .polywear.lock is held locked (flock) for as long as
a ResultsDir lives, so that two runs never write into one folder. **/
#pragma once

#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "core/json_io.h"

namespace polywear {

/** A tidy table: one column per quantity, the unit in its name ("angle_deg"). **/
class CsvTable {
 public:
  CsvTable& add(std::string name, std::vector<double> values);
  CsvTable& addText(std::string name, std::vector<std::string> values);
  std::size_t rows() const;
  std::size_t columns() const { return columns_.size(); }
  const std::vector<double>& column(const std::string& name) const;
  /** Comma-separated with a header line; numbers with 10 significant digits. **/
  std::string csv() const;
  /** Whitespace-separated with a '#' header, for gnuplot. **/
  std::string dat() const;

 private:
  struct Column {
    std::string name;
    std::vector<double> numbers;
    std::vector<std::string> text;
    bool is_text = false;
  };
  std::string render(const char* sep, bool comment_header) const;
  std::vector<Column> columns_;
};

class ResultsDir {
 public:
  /** What to do when the folder holds an earlier polywear result (a manifest.json,
  resolved.json or summary.json). **/
  enum class Earlier {
    Refuse,    ///< stop with InputError, nothing written (a new run)
    Continue,  ///< keep it and add to it (--resume)
    Overwrite  ///< remove the files its manifest lists first (--overwrite)
  };

  /** Locks the folder, creates it (and figures/) and deals with an earlier result as
  `earlier` says. Throws InputError, before anything is written, when another process
  holds the lock (naming its pid), when an earlier result is refused, and when the
  folder cannot be created or written, so that a run fails before any long work
  starts. **/
  explicit ResultsDir(std::filesystem::path root, Earlier earlier = Earlier::Refuse);
  /** A results folder inside `parent` for a part of its run that is a results folder of
  its own (the evolution of one model of compare_contact): created with its figures/,
  covered by the parent's lock, its files listed in the parent's manifest (as
  `subfolder/NAME`), so that --overwrite of the parent removes them too. The parent
  must outlive it. **/
  ResultsDir(const ResultsDir& parent, const std::string& subfolder);
  ~ResultsDir();
  ResultsDir(const ResultsDir&) = delete;
  ResultsDir& operator=(const ResultsDir&) = delete;

  static constexpr const char* kManifestName = "manifest.json";
  static constexpr const char* kLockName = ".polywear.lock";

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path path(const std::string& relative) const { return root_ / relative; }
  std::filesystem::path figuresDir() const { return root_ / "figures"; }
  std::filesystem::path checkpointDir() const { return root_ / "checkpoint"; }

  void writeText(const std::string& relative, const std::string& content) const;
  void writeJson(const std::string& relative, const Json& value) const;
  void writeCsv(const std::string& relative, const CsvTable& table) const;
  /** Lists a file in the manifest before it is written by other means than the
  write functions above (a figure that gnuplot draws). **/
  void recordFile(const std::string& relative) const;

 private:
  void lockOrThrow(bool create);
  void removeEarlierRun();
  void removeStaleTemporaries() const;
  std::filesystem::path root_;
  const ResultsDir* parent_ = nullptr;  ///< a subfolder's parent, which keeps the manifest
  std::string prefix_;                  ///< the subfolder's path in the parent
  int lock_fd_ = -1;
  mutable std::mutex manifest_mutex_;
  mutable std::set<std::string> manifest_;
};

}  // namespace polywear
