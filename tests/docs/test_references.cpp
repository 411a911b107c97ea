// Every document, section and file the tree cites exists: "METHOD §n" (and "§n step k")
// must be a numbered section (and step) of docs/METHOD.md, "ARCHITECTURE §n" one of
// docs/ARCHITECTURE.md, and every header, source or Markdown file named in a comment, a
// README, a help text or an experiment description must be a file of the repository (or
// one the build generates from it). A regression guard: the citation checker is itself
// checked on texts with known dangling citations.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/** A document's numbered sections ("## n. Title") and, per section, its numbered steps
(list items "k. " at the start of a line). **/
struct Sections {
  std::map<int, std::set<int>> steps;
  bool has(int n) const { return steps.count(n) != 0; }
};

Sections readSections(const std::string& text) {
  Sections s;
  std::istringstream in(text);
  std::string line;
  int current = -1;
  const std::regex heading(R"(^## (\d+)\. )"), step(R"(^(\d+)\. )");
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, heading)) {
      current = std::stoi(m[1]);
      s.steps[current];
    } else if (line.rfind("## ", 0) == 0) {
      current = -1;
    } else if (current >= 0 && std::regex_search(line, m, step)) {
      s.steps[current].insert(std::stoi(m[1]));
    }
  }
  return s;
}

/** The tree as relative paths with '/', build folders and version control left out. **/
std::set<std::string> listTree(const fs::path& root) {
  std::set<std::string> files;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name.rfind('.', 0) == 0 || name.rfind("build", 0) == 0 ||
                               fs::exists(it->path() / "CMakeCache.txt"))) {
      if (name != ".ci") it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) files.insert(fs::relative(it->path(), root).generic_string());
  }
  return files;
}

class Checker {
 public:
  Checker(std::set<std::string> files, Sections method, Sections architecture)
      : files_(std::move(files)),
        method_(std::move(method)),
        architecture_(std::move(architecture)) {
    for (const std::string& f : files_) basenames_.insert(fs::path(f).filename().string());
  }

  /** The dangling citations of `text`, the content of the file `file` (relative). **/
  std::vector<std::string> check(const std::string& file, const std::string& raw) const {
    std::vector<std::string> problems;
    // A citation may wrap onto the next comment line: join lines, dropping the comment
    // markers at their start.
    static const std::regex wrap(R"(\n[ \t]*(?://+|#+|\*+(?!\*))?[ \t]*)");
    const std::string text = std::regex_replace(raw, wrap, " ");
    checkSections(file, text, problems);
    checkFiles(file, text, problems);
    return problems;
  }

 private:
  void checkSections(const std::string& file, const std::string& text,
                     std::vector<std::string>& problems) const {
    if (text.find("METHOD") == std::string::npos && text.find("ARCHITECTURE") == std::string::npos)
      return;
    static const std::regex cite(
        R"((METHOD|ARCHITECTURE)(\.md)?(?: section |[ ]?§)(\d+)((?:\s*(?:–|-|,|and)\s*§\d+)*)(?:\s+steps?\s+(\d+)(?:\s*(?:–|-)\s*(\d+))?)?)");
    static const std::regex more(R"((–|-|,|and)\s*§(\d+))");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), cite);
         it != std::sregex_iterator(); ++it) {
      const std::smatch& m = *it;
      const Sections& doc = m[1] == "METHOD" ? method_ : architecture_;
      const std::string name = "docs/" + m[1].str() + ".md";
      std::vector<int> sections = {std::stoi(m[3])};
      const std::string rest = m[4];
      for (auto r = std::sregex_iterator(rest.begin(), rest.end(), more);
           r != std::sregex_iterator(); ++r) {
        const int to = std::stoi((*r)[2]);
        if ((*r)[1] == "–" || (*r)[1] == "-")
          for (int k = sections.back() + 1; k < to; ++k) sections.push_back(k);
        sections.push_back(to);
      }
      for (int n : sections)
        if (!doc.has(n))
          problems.push_back(file + ": '" + m[0].str() + "': " + name + " has no section " +
                             std::to_string(n));
      if (m[5].matched) {
        const int first = std::stoi(m[5]), last = m[6].matched ? std::stoi(m[6]) : first;
        for (int k = first; k <= last; ++k)
          if (doc.has(sections.back()) && !doc.steps.at(sections.back()).count(k))
            problems.push_back(file + ": '" + m[0].str() + "': section " +
                               std::to_string(sections.back()) + " of " + name + " has no step " +
                               std::to_string(k));
      }
    }
    // A citation that names no section number cannot be followed.
    static const std::regex vague(R"((METHOD|ARCHITECTURE)(\.md)? ?("|\d))");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), vague);
         it != std::sregex_iterator(); ++it)
      problems.push_back(file + ": '" + (*it)[0].str() +
                         "…': cite a section as \"METHOD §n\" or \"ARCHITECTURE §n\"");
  }

  void checkFiles(const std::string& file, const std::string& text,
                  std::vector<std::string>& problems) const {
    // Headers, sources and documents anywhere; model files by their models/ folder.
    static const std::regex named(
        R"((?:^|[^\w/.$<>{}@-])((?:[\w.-]+/)*[\w-]+(?:\.[\w-]+)*\.(?:h|hpp|cpp|md))(?![\w/]))");
    static const std::regex model(
        R"((?:^|[^\w/.-])((?:models/)?(?:vehicles|profiles|oor|track|contact|experiments)/[\w-]+(?:\.[\w-]+)*\.json)(?![\w/]))");
    const bool in_tests = file.rfind("tests/", 0) == 0;  // tests name files they write
    for (const std::regex* re : {&named, &model}) {
      if (re == &model && in_tests) continue;
      for (auto it = std::sregex_iterator(text.begin(), text.end(), *re);
           it != std::sregex_iterator(); ++it) {
        const std::string ref = (*it)[1];
        if (!resolves(file, ref))
          problems.push_back(file + ": names '" + ref + "', which is not in the repository");
      }
    }
  }

  bool resolves(const std::string& file, const std::string& ref) const {
    // Placeholders of examples, and headers the build writes.
    static const std::set<std::string> not_files = {
        "my_wear.cpp",   "my_model.cpp", "models/vehicles/NAME.json", "default_experiment.h",
        "report_css.h", "report_js.h",  "report_echarts.h"};
    if (not_files.count(ref)) return true;
    const fs::path dir = fs::path(file).parent_path();
    for (const fs::path& base :
         {dir, fs::path(), fs::path("host/include"), fs::path("host/src"), fs::path("docs"),
          fs::path("models"), fs::path("tests"), fs::path("plugins")}) {
      const std::string p = (base / ref).lexically_normal().generic_string();
      if (files_.count(p) || files_.count(p + ".in")) return true;
    }
    if (ref.find('/') == std::string::npos) return basenames_.count(ref) != 0;
    // An include path relative to a folder of its own (common/format.h).
    const std::string suffix = "/" + ref;
    return std::any_of(files_.begin(), files_.end(), [&](const std::string& f) {
      return f.size() > suffix.size() &&
             f.compare(f.size() - suffix.size(), suffix.size(), suffix) == 0;
    });
  }

  std::set<std::string> files_, basenames_;
  Sections method_, architecture_;
};

Checker makeChecker() {
  const fs::path root = test::projectDir();
  return Checker(listTree(root), readSections(readAll(root / "docs" / "METHOD.md")),
                 readSections(readAll(root / "docs" / "ARCHITECTURE.md")));
}

TEST(References, TheCheckerFindsDanglingCitations) {
  const Checker c = makeChecker();
  EXPECT_TRUE(c.check("host/x.cpp",
                      "(METHOD §3 step 2) and METHOD §5–§7, ARCHITECTURE §5; "
                      "polywear/wear_support.h, docs/METHOD.md, "
                      "models/experiments/default_evolution.json")
                  .empty());
  EXPECT_TRUE(c.check("host/x.cpp", "// the update of METHOD §3\n// step 4\n").empty());
  // The missing document's name is put together here, so that the tree never names it.
  const std::string missing_doc = std::string("see ") + "NOTES" + ".md";
  for (const std::string& bad : std::vector<std::string>{
           "METHOD §99", "METHOD §3 step 9", "METHOD §10–§13", "ARCHITECTURE \"Results folder\"",
           "METHOD 3", "ARCHITECTURE §42", "the shared sections come from schema_parts.h",
           missing_doc, "experiments/no_such_experiment.json"})
    EXPECT_EQ(c.check("host/x.cpp", bad).size(), 1u) << bad;
}

TEST(References, EveryCitedDocumentSectionAndFileExists) {
  const fs::path root = test::projectDir();
  const Checker c = makeChecker();
  static const std::set<std::string> text_ext = {".h",   ".hpp",   ".cpp", ".md", ".json",
                                                 ".txt", ".cmake", ".in",  ".sh"};
  std::vector<std::string> problems;
  std::size_t checked = 0;
  for (const std::string& f : listTree(root)) {
    const fs::path p(f);
    const bool script = f == "setup.sh" || f == ".ci/run";
    if (!script && !text_ext.count(p.extension().string())) continue;
    if (f.rfind("tests/fuzz/corpus/", 0) == 0 || f == "tests/docs/test_references.cpp") continue;
    if (fs::file_size(root / p) > 200000) continue;  // data, not prose
    for (std::string& problem : c.check(f, readAll(root / p))) problems.push_back(problem);
    ++checked;
  }
  EXPECT_GT(checked, 200u);
  std::string all;
  for (const std::string& problem : problems) all += "  " + problem + "\n";
  EXPECT_TRUE(problems.empty()) << problems.size() << " dangling citation(s):\n" << all;
}

}  // namespace
}  // namespace polywear
