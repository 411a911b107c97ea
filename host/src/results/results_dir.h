/** @file
The results folder (ARCHITECTURE "Results folder"): resolved.json, summary.json, tidy
CSV tables with units in the column names, figures/ and checkpoint/. Every file is
written atomically. **/
#pragma once

#include <filesystem>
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
  /** Creates the folder (and figures/). Throws InputError when it cannot be created or
  written, so that a run fails before any long work starts. **/
  explicit ResultsDir(std::filesystem::path root);

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path path(const std::string& relative) const { return root_ / relative; }
  std::filesystem::path figuresDir() const { return root_ / "figures"; }
  std::filesystem::path checkpointDir() const { return root_ / "checkpoint"; }

  void writeText(const std::string& relative, const std::string& content) const;
  void writeJson(const std::string& relative, const Json& value) const;
  void writeCsv(const std::string& relative, const CsvTable& table) const;

 private:
  void removeStaleTemporaries() const;
  std::filesystem::path root_;
};

}  // namespace polywear
