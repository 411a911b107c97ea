/** @file
The three ways a command ends: done (0), wrong input (2) and failed run (3). **/
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace polywear {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInput = 2;
inline constexpr int kExitRun = 3;

/** One problem with the input, located by a JSON pointer (or a file and line). **/
struct Diagnostic {
  std::string where;    ///< "/wear/params/hardness_Pa", "file.json:3:14", or a file name
  std::string message;  ///< what is wrong and what is allowed
  std::string str() const { return where.empty() ? message : where + ": " + message; }
};

/** Collects input problems so that all of them are reported at once. **/
class Diagnostics {
 public:
  void add(std::string where, std::string message) {
    items_.push_back({std::move(where), std::move(message)});
  }
  void append(const Diagnostics& other) {
    items_.insert(items_.end(), other.items_.begin(), other.items_.end());
  }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  /** Throws InputError if anything was collected. **/
  void throwIfAny(const std::string& context = {}) const;

 private:
  std::vector<Diagnostic> items_;
};

/** The input is wrong: nothing was run. Exit status 2. **/
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  InputError(const std::string& context, std::vector<Diagnostic> items);
  const std::vector<Diagnostic>& items() const { return items_; }

 private:
  std::vector<Diagnostic> items_;
};

/** The run failed (a plug-in error, contact loss, integrator failure). Results
finished so far are on disk. Exit status 3. **/
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace polywear
