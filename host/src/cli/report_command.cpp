#include "cli/report_command.h"

#include <iostream>
#include <memory>

#include "core/errors.h"
#include "core/json_io.h"
#include "results/report.h"

namespace polywear {
namespace fs = std::filesystem;

void addReportCommands(CLI::App& app, GlobalOptions& /*global*/, std::vector<Command>& commands) {
  {
    auto dir = std::make_shared<std::string>();
    CLI::App* r = app.add_subcommand(
        "report", "rebuild the report of a results folder (DIR/index.html: open it in a browser)");
    r->add_option("results", *dir, "results folder")->required()->type_name("RESULTS_DIR");
    commands.push_back(
        {r, [dir] {
           const fs::path d(*dir);
           std::error_code ec;
           if (!fs::is_directory(d, ec)) throw InputError("", {{*dir, "no such folder"}});
           if (!fs::exists(d / "resolved.json", ec) && !fs::exists(d / "summary.json", ec))
             throw InputError("", {{*dir,
                                    "no resolved.json or summary.json here; "
                                    "is it a polywear results folder?"}});
           // Not through ResultsDir: opening one tidies the folder, which
           // must not touch a run that is still writing into it.
           writeFileAtomic(d / "index.html", buildReportHtml(fs::weakly_canonical(d, ec)));
           std::cout << "report: " << (d / "index.html").string() << "\n";
           return kExitOk;
         }});
  }
  {
    struct State {
      std::vector<std::string> dirs;
      std::string out;
    };
    auto s = std::make_shared<State>();
    CLI::App* c = app.add_subcommand(
        "compare", "put results folders of one experiment type side by side (OUT/index.html)");
    c->add_option("results", s->dirs, "results folders (two or more)")
        ->required()
        ->expected(2, -1)
        ->type_name("RESULTS_DIR");
    c->add_option("--out", s->out, "folder of the comparison page")->required()->type_name("DIR");
    commands.push_back(
        {c, [s] {
           std::vector<fs::path> dirs(s->dirs.begin(), s->dirs.end());
           const fs::path out(s->out);
           const std::string html = buildComparisonHtml(dirs, out);
           std::error_code ec;
           fs::create_directories(out, ec);
           if (ec) throw InputError("", {{s->out, "cannot create the folder: " + ec.message()}});
           writeFileAtomic(out / "index.html", html);
           std::cout << "comparison: " << (out / "index.html").string() << "\n";
           return kExitOk;
         }});
  }
}

}  // namespace polywear
