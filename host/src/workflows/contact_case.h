/** @file
One contact case (`polywear contact CASE.json`): its schema and validation, the solution
by a contact plug-in with the optional wear model evaluated on it, and the patch fields
written as CSV with their figure. The command line (cli/contact_command.cpp) only reads
the arguments and prints what this returns. The case file is validated like an
experiment file: every problem is reported with its JSON path and the allowed range,
and nothing is solved (exit 2). **/
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "core/errors.h"
#include "core/json_io.h"
#include "geometry/contact_geometry.h"
#include "plugins/plugin_host.h"
#include "polywear/values.h"

namespace polywear {

/** Schema of a contact case (the keys are described in it). **/
Json contactCaseSchema();

/** Reads and validates a case file, defaults filled in. Throws InputError listing every
problem. **/
Json loadContactCase(const std::filesystem::path& file, const PluginHost& plugins);

/** A solved case. `patch` points into `elements`: the struct is moved, never copied. **/
struct ContactCaseSolution {
  ContactCaseSolution() = default;
  ContactCaseSolution(const ContactCaseSolution&) = delete;
  ContactCaseSolution& operator=(const ContactCaseSolution&) = delete;
  ContactCaseSolution(ContactCaseSolution&&) = default;
  ContactCaseSolution& operator=(ContactCaseSolution&&) = default;

  PluginInfo contact_info;
  ContactInput input;
  ContactOutput output;
  /** With profiles: the contact point the geometry found. **/
  std::optional<geometry::WheelRailContact> where;
  /** With a wear section: the wear model and its result on the solved contact. **/
  std::optional<PluginInfo> wear_info;
  WearOutput wear;
  std::vector<PatchElement> elements;
  PatchBuffer patch{};
  /** What `--json` prints and `contact.json` holds. **/
  Json report;
};

/** Solves a validated case; `want_fields` asks for the patch solution (an InputError at
`--fields` when the plug-in has none). **/
ContactCaseSolution solveContactCase(const PluginHost& plugins, const Json& contact_case,
                                     bool want_fields);

struct ContactFieldFiles {
  std::filesystem::path fields;
  std::optional<std::filesystem::path> figure;  ///< empty when gnuplot is not available
};

/** Writes the patch fields of a case solved with `want_fields` into `dir` (CSV, the
report as contact.json, and the figure). **/
ContactFieldFiles writeContactFields(const std::filesystem::path& dir,
                                     const ContactCaseSolution& s);

}  // namespace polywear
