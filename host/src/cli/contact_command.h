/** @file
`polywear contact CASE.json [--json] [--fields DIR]`: one contact case solved by one
contact plug-in (workflows/contact_case.h), printed as text or JSON. **/
#pragma once

#include <filesystem>
#include <optional>

#include "plugins/plugin_host.h"

namespace polywear {

/** Solves a case and prints it (text or JSON); with `fields_dir`, writes the patch
fields as CSV and a figure there. Returns the exit status. **/
int runContactCommand(const PluginHost& plugins, const std::filesystem::path& case_file, bool json,
                      const std::optional<std::filesystem::path>& fields_dir);

}  // namespace polywear
