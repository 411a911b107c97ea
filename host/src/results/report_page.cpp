#include "results/report_page.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "polywear/version.h"
#include "report_css.h"
#include "report_echarts.h"
#include "report_js.h"

namespace polywear::report {
namespace fs = std::filesystem;

namespace {

/** Splits one CSV line; cells in double quotes may hold commas and doubled quotes. **/
std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  out.push_back(cell);
  return out;
}

/** A script's text made safe inside <script>: "</script" would end the element; in a
string or a regular expression "<\/" reads the same. **/
std::string scriptSafe(std::string text) {
  for (std::size_t p = 0; (p = text.find("</", p)) != std::string::npos; p += 3) {
    std::string next = text.substr(p + 2, 6);
    std::transform(next.begin(), next.end(), next.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (next == "script") text.replace(p, 2, "<\\/");
  }
  return text;
}

std::string scalarText(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_null()) return "null";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number()) return formatShort(v.get<double>(), 6);
  return v.dump();
}

void treeNode(const Json& v, const std::string& label, int depth, std::string& out) {
  const bool container = v.is_object() || v.is_array();
  if (!container) {
    out += "<div class=\"leaf\"><span class=\"key\">" + escapeHtml(label) +
           "</span>: <span class=\"value\">" +
           escapeHtml(v.is_string() ? v.dump() : scalarText(v)) + "</span></div>";
    return;
  }
  // Short lists of numbers read best on one line.
  if (v.is_array()) {
    bool flat = v.size() <= 12;
    for (const Json& e : v) flat = flat && !e.is_object() && !e.is_array();
    if (flat) {
      std::string items;
      for (std::size_t i = 0; i < v.size(); ++i) items += (i ? ", " : "") + scalarText(v[i]);
      out += "<div class=\"leaf\"><span class=\"key\">" + escapeHtml(label) +
             "</span>: <span class=\"value\">[" + escapeHtml(items) + "]</span></div>";
      return;
    }
  }
  out += std::string("<details") + (depth == 0 ? " open" : "") + "><summary><span class=\"key\">" +
         escapeHtml(label) + "</span> <span class=\"note\">" +
         (v.is_object() ? "{" + std::to_string(v.size()) + " keys}"
                        : "[" + std::to_string(v.size()) + " items]") +
         "</span></summary>";
  if (v.is_object()) {
    for (const auto& [k, sub] : v.items()) treeNode(sub, k, depth + 1, out);
  } else {
    for (std::size_t i = 0; i < v.size(); ++i) treeNode(v[i], std::to_string(i), depth + 1, out);
  }
  out += "</details>";
}

}  // namespace

// --- CsvData ---------------------------------------------------------------------------

std::optional<CsvData> CsvData::read(const fs::path& file, std::uintmax_t max_bytes,
                                     std::string* why) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) {
    if (why) *why = file.filename().string() + " is missing";
    return std::nullopt;
  }
  if (size > max_bytes) {
    if (why)
      *why = file.filename().string() + " is " + std::to_string(size >> 20) +
             " MiB, too large to embed in a page";
    return std::nullopt;
  }
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) {
    if (why) *why = file.filename().string() + " has no header line";
    return std::nullopt;
  }
  CsvData d;
  d.names_ = splitCsvLine(line);
  while (std::getline(in, line))
    if (!line.empty()) d.cells_.push_back(splitCsvLine(line));
  return d;
}

std::vector<std::string> CsvData::readHeader(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) return {};
  return splitCsvLine(line);
}

int CsvData::indexOf(const std::string& column) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == column) return static_cast<int>(i);
  return -1;
}

bool CsvData::has(const std::string& column) const {
  return indexOf(column) >= 0;
}

std::vector<double> CsvData::numbers(const std::string& column) const {
  const int j = indexOf(column);
  std::vector<double> out;
  if (j < 0) return out;
  out.reserve(cells_.size());
  for (const auto& row : cells_) {
    const std::size_t k = static_cast<std::size_t>(j);
    if (k >= row.size() || row[k].empty()) {
      out.push_back(NAN);
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(row[k].c_str(), &end);
    out.push_back(end && *end == '\0' ? v : NAN);
  }
  return out;
}

std::vector<std::string> CsvData::text(const std::string& column) const {
  const int j = indexOf(column);
  std::vector<std::string> out;
  if (j < 0) return out;
  for (const auto& row : cells_) {
    const std::size_t k = static_cast<std::size_t>(j);
    out.push_back(k < row.size() ? row[k] : std::string());
  }
  return out;
}

// --- ReportFolder ----------------------------------------------------------------------

std::string ReportFolder::type() const {
  if (summary.is_object() && summary.contains("type") && summary["type"].is_string())
    return summary["type"].get<std::string>();
  if (resolved.is_object() && resolved.contains("type") && resolved["type"].is_string())
    return resolved["type"].get<std::string>();
  return "";
}

const Json* ReportFolder::find(const std::string& pointer) const {
  if (!summary.is_object()) return nullptr;
  try {
    const Json::json_pointer p(pointer);
    if (!summary.contains(p)) return nullptr;
    return &summary.at(p);
  } catch (const std::exception&) {
    return nullptr;
  }
}

std::optional<CsvData> ReportFolder::csv(const std::string& name, std::string* why) const {
  // A page embeds what it draws; a table larger than this is linked, not drawn.
  constexpr std::uintmax_t kMaxBytes = 64u << 20;
  return CsvData::read(dir / name, kMaxBytes, why);
}

bool ReportFolder::hasFigure(const std::string& stem) const {
  return std::find(figures.begin(), figures.end(), "figures/" + stem + ".png") != figures.end();
}

ReportFolder readFolder(const fs::path& dir) {
  ReportFolder f;
  f.dir = dir;
  auto readJson = [&](const char* name, Json& into) {
    std::error_code ec;
    if (!fs::exists(dir / name, ec)) return;
    try {
      into = readJsonFile(dir / name);
    } catch (const std::exception& e) {
      f.problems.push_back(std::string(name) + " could not be read: " + e.what());
    }
  };
  readJson("resolved.json", f.resolved);
  readJson("summary.json", f.summary);
  readJson("run_status.json", f.run_status);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    std::error_code ignored;
    if (!name.empty() && name[0] != '.' && e.path().extension() == ".csv" &&
        e.is_regular_file(ignored))
      f.csv_files.push_back(name);
  }
  std::vector<std::string> scripts;
  for (const auto& e : fs::directory_iterator(dir / "figures", ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    if (e.path().extension() == ".png") f.figures.push_back("figures/" + name);
    if (e.path().extension() == ".gp") scripts.push_back(e.path().stem().string());
  }
  std::sort(f.csv_files.begin(), f.csv_files.end());
  std::sort(f.figures.begin(), f.figures.end());
  std::sort(scripts.begin(), scripts.end());
  for (const std::string& s : scripts)
    if (!f.hasFigure(s)) f.undrawn.push_back(s);
  return f;
}

// --- cells -----------------------------------------------------------------------------

std::string escapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string formatShort(double v, int significant) {
  if (!std::isfinite(v)) return "n/a";
  if (v == 0.0) return "0";
  const double a = std::abs(v);
  char buf[64];
  std::string s;
  if (a >= 1e-3 && a < 1e6) {
    if (v == std::round(v)) {
      std::snprintf(buf, sizeof buf, "%.0f", v);
      return buf;
    }
    // A value that rounds to a whole number it is not (a growth ratio of 1.00001) gets
    // the digits that tell it apart.
    const int leading = static_cast<int>(std::floor(std::log10(a)));
    for (int digits = significant; digits <= 10; ++digits) {
      std::snprintf(buf, sizeof buf, "%.*f", std::max(0, digits - 1 - leading), v);
      s = buf;
      if (s.find('.') != std::string::npos) {
        while (!s.empty() && s.back() == '0') s.pop_back();
        if (!s.empty() && s.back() == '.') s.pop_back();
      }
      if (s.find('.') != std::string::npos) break;
    }
    return s;
  }
  std::snprintf(buf, sizeof buf, "%.*e", significant - 1, v);
  s = buf;
  // 1.000e-05 reads as 1e-05.
  const std::size_t e = s.find('e');
  std::string mantissa = s.substr(0, e);
  if (mantissa.find('.') != std::string::npos) {
    while (mantissa.back() == '0') mantissa.pop_back();
    if (mantissa.back() == '.') mantissa.pop_back();
  }
  return mantissa + s.substr(e);
}

Cell textCell(const std::string& text) {
  return {text, "", false, "", ""};
}

Cell numberCell(double value, const std::string& unit) {
  return {formatShort(value) + (unit.empty() ? "" : " " + unit), "", true, "", ""};
}

Cell summaryCell(const ReportFolder& folder, const std::string& pointer, const std::string& unit) {
  const Json* v = folder.find(pointer);
  if (!v) return {"n/a", "", false, "missing", ""};
  Cell c;
  c.path = pointer;
  if (v->is_number()) {
    c.text = formatShort(v->get<double>()) + (unit.empty() ? "" : " " + unit);
    c.number = true;
  } else if (v->is_null()) {
    c.text = "none";
  } else if (v->is_array()) {
    // A list of numbers "1, 2, 3"; a list of ranges "-10, -9.5; 9.5, 10".
    auto item = [](const Json& e) {
      return e.is_number() ? formatShort(e.get<double>()) : scalarText(e);
    };
    std::string s;
    for (std::size_t i = 0; i < v->size(); ++i) {
      const Json& e = (*v)[i];
      if (e.is_array()) {
        s += i ? "; " : "";
        for (std::size_t k = 0; k < e.size(); ++k) s += (k ? ", " : "") + item(e[k]);
      } else {
        s += (i ? ", " : "") + item(e);
      }
    }
    c.text = v->empty() ? "none" : s + (unit.empty() ? "" : " " + unit);
  } else {
    c.text = scalarText(*v);
  }
  return c;
}

// --- ReportPage ------------------------------------------------------------------------

ReportPage::ReportPage(std::string title, std::string kind)
    : title_(std::move(title)), kind_(std::move(kind)) {}

void ReportPage::addWarning(const std::string& text) {
  warnings_.push_back(text);
}

void ReportPage::beginSection(const std::string& title, const std::string& id) {
  body_ += "<section" + (id.empty() ? std::string() : " id=\"" + escapeHtml(id) + "\"") + "><h2>" +
           escapeHtml(title) + "</h2>";
}

void ReportPage::endSection() {
  body_ += "</section>";
}

void ReportPage::heading(const std::string& text) {
  body_ += "<h3>" + escapeHtml(text) + "</h3>";
}

void ReportPage::paragraph(const std::string& text) {
  body_ += "<p>" + escapeHtml(text) + "</p>";
}

void ReportPage::note(const std::string& text) {
  body_ += "<p class=\"note\" data-note>" + escapeHtml(text) + "</p>";
}

void ReportPage::table(const std::vector<std::string>& header,
                       const std::vector<std::vector<Cell>>& rows, const std::string& caption,
                       const std::vector<std::string>& row_classes) {
  std::string t = "<table>";
  if (!caption.empty()) t += "<caption>" + escapeHtml(caption) + "</caption>";
  t += "<thead><tr>";
  for (const std::string& h : header) t += "<th>" + escapeHtml(h) + "</th>";
  t += "</tr></thead><tbody>";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    t += r < row_classes.size() && !row_classes[r].empty()
             ? "<tr class=\"" + escapeHtml(row_classes[r]) + "\">"
             : std::string("<tr>");
    for (const Cell& c : rows[r]) {
      std::string cls = c.number ? "num" : "";
      if (!c.css.empty()) cls += (cls.empty() ? "" : " ") + c.css;
      t += "<td" + (cls.empty() ? std::string() : " class=\"" + cls + "\"") +
           (c.path.empty() ? std::string() : " data-summary-path=\"" + escapeHtml(c.path) + "\"") +
           (c.run.empty() ? std::string() : " data-run=\"" + escapeHtml(c.run) + "\"") + ">" +
           escapeHtml(c.text) + "</td>";
    }
    t += "</tr>";
  }
  body_ += t + "</tbody></table>";
}

void ReportPage::image(const std::string& src, const std::string& caption) {
  body_ += "<figure><img src=\"" + escapeHtml(src) + "\" alt=\"" + escapeHtml(caption) +
           "\" loading=\"eager\"><figcaption>" + escapeHtml(caption) + "</figcaption></figure>";
}

void ReportPage::chart(const Json& spec, const std::string& css) {
  body_ += "<div class=\"chart" + (css.empty() ? std::string() : " " + css) + "\" data-chart=\"" +
           std::to_string(charts_.size()) + "\"></div>";
  charts_.push_back(spec);
}

std::string ReportPage::render(const std::string& footer) const {
  std::string data = charts_.dump(-1, ' ', false, Json::error_handler_t::replace);
  // '<' only occurs inside JSON strings, where \u003c reads back the same; so the data
  // can never end its <script> element.
  std::string safe;
  safe.reserve(data.size());
  for (char c : data) safe += c == '<' ? std::string("\\u003c") : std::string(1, c);

  std::string w;
  if (!warnings_.empty()) {
    w = "<section class=\"warnings\" id=\"warnings\"><h2>Warnings</h2>";
    for (const std::string& s : warnings_)
      w += "<div class=\"warning\" data-warning>" + escapeHtml(s) + "</div>";
    w += "</section>";
  }
  std::string out;
  out.reserve(data.size() + body_.size() + 1200000);
  out +=
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<meta name=\"generator\" content=\"polywear " POLYWEAR_VERSION_STRING
      "\">\n"
      // Nothing on this page may come from the network: scripts and styles are inline,
      // figures are files beside it.
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
      "script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src 'self' file: data: blob:; "
      "base-uri 'none'; form-action 'none'\">\n<title>" +
      escapeHtml(title_) + "</title>\n<style>\n" + kReportCss +
      "</style>\n"
      // Listens before anything loads, so that a blocked request of the page is seen.
      "<script>window.polywearBlocked = [];\n"
      "document.addEventListener('securitypolicyviolation', function (e) {\n"
      "  window.polywearBlocked.push(e.blockedURI + ' (' + e.violatedDirective + ')');\n"
      "});</script>\n</head>\n<body>\n";
  out += "<header class=\"top\"><div class=\"kind\">" + escapeHtml(kind_) + "</div><h1>" +
         escapeHtml(title_) + "</h1>" + header_ + "</header>\n<main>" + w + body_ +
         "</main>\n<footer>" + footer + "</footer>\n";
  out += "<script type=\"application/json\" id=\"polywear-charts\">" + safe + "</script>\n";
  out += "<script>/* Apache ECharts 5.6.0, Apache License 2.0 */\n" + scriptSafe(kReportEchartsJs) +
         "\n</script>\n";
  out += "<script>\n" + scriptSafe(kReportJs) + "\n</script>\n</body></html>\n";
  return out;
}

std::string jsonTreeHtml(const Json& value, const std::string& root_label) {
  std::string out =
      "<details class=\"tree\" open><summary>" + escapeHtml(root_label) + "</summary>";
  if (value.is_object()) {
    for (const auto& [k, sub] : value.items()) treeNode(sub, k, 1, out);
  } else {
    treeNode(value, root_label, 1, out);
  }
  return out + "</details>";
}

}  // namespace polywear::report
