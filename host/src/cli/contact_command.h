/** @file
`polywear contact CASE.json [--json] [--fields DIR]`: one contact case solved by one
contact plug-in, so that models can be compared side by side (ARCHITECTURE §4). The case file is
validated like an experiment file: every problem is reported with its JSON path and the allowed
range, and nothing is solved (exit 2). **/
#pragma once

#include <filesystem>
#include <optional>

#include "core/errors.h"
#include "core/json_io.h"
#include "geometry/contact_geometry.h"
#include "plugins/plugin_host.h"
#include "polywear/values.h"
#include "workflows/contact_input.h"

namespace polywear {

/** Schema of a contact case (see contact_command.cpp for the keys). **/
Json contactCaseSchema();

/** Reads and validates a case file, defaults filled in. Throws InputError listing every
problem. **/
Json loadContactCase(const std::filesystem::path& file, const PluginHost& plugins);

/** Solves a case and prints it (text or JSON); with `fields_dir`, writes the patch
fields as CSV and a figure there. Returns the exit status. **/
int runContactCommand(const PluginHost& plugins, const std::filesystem::path& case_file, bool json,
                      const std::optional<std::filesystem::path>& fields_dir);

}  // namespace polywear
