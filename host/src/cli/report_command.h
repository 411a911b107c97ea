/** @file
`polywear report DIR`: rebuilds the results report DIR/index.html from what the folder
holds (results/report.h). `polywear compare DIR1 DIR2 [...] --out DIR`: a page that puts
runs of one type side by side, written as DIR/index.html. **/
#pragma once

#include <CLI/CLI.hpp>

#include <vector>

#include "cli/commands.h"

namespace polywear {

void addReportCommands(CLI::App& app, GlobalOptions& global, std::vector<Command>& commands);

}  // namespace polywear
