#include "support/report_dom.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace polywear::test {

std::string stripScripts(const std::string& html) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = html.find("<script", at);
    if (open == std::string::npos) break;
    const std::size_t body = html.find('>', open);
    const std::size_t close = html.find("</script>", body);
    if (body == std::string::npos || close == std::string::npos) break;
    out.append(html, at, body + 1 - at);
    at = close;
  }
  out.append(html, at, std::string::npos);
  return out;
}

std::string htmlUnescape(const std::string& t) {
  std::string out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] != '&') {
      out += t[i];
      continue;
    }
    const std::size_t semi = t.find(';', i);
    if (semi == std::string::npos) {
      out += t[i];
      continue;
    }
    const std::string e = t.substr(i + 1, semi - i - 1);
    if (e == "amp")
      out += '&';
    else if (e == "lt")
      out += '<';
    else if (e == "gt")
      out += '>';
    else if (e == "quot")
      out += '"';
    else if (e == "#39")
      out += '\'';
    else if (!e.empty() && e[0] == '#')
      out += static_cast<char>(std::atoi(e.c_str() + 1));
    else {
      out += t[i];
      continue;
    }
    i = semi;
  }
  return out;
}

std::vector<std::string> tagsWith(const std::string& dom, const std::string& name) {
  std::vector<std::string> out;
  const std::string needle = " " + name;
  for (std::size_t at = dom.find(needle); at != std::string::npos; at = dom.find(needle, at + 1)) {
    const char next = at + needle.size() < dom.size() ? dom[at + needle.size()] : '\0';
    if (next != '=' && next != ' ' && next != '>') continue;
    const std::size_t open = dom.rfind('<', at), close = dom.find('>', at);
    if (open == std::string::npos || close == std::string::npos) continue;
    out.push_back(dom.substr(open + 1, close - open - 1));
  }
  return out;
}

std::string attributeOf(const std::string& tag, const std::string& name) {
  const std::string needle = " " + name + "=\"";
  const std::size_t at = tag.find(needle);
  if (at == std::string::npos) return "";
  const std::size_t start = at + needle.size(), end = tag.find('"', start);
  return htmlUnescape(tag.substr(start, end - start));
}

std::string textAfter(const std::string& dom, const std::string& marker) {
  const std::size_t at = dom.find(marker);
  if (at == std::string::npos) return "";
  const std::size_t start = dom.find('>', at) + 1, end = dom.find('<', start);
  return htmlUnescape(dom.substr(start, end - start));
}

std::vector<ShownValue> shownSummaryValues(const std::string& dom) {
  std::vector<ShownValue> out;
  const std::string needle = " data-summary-path=\"";
  for (std::size_t at = dom.find(needle); at != std::string::npos; at = dom.find(needle, at + 1)) {
    const std::size_t open = dom.rfind('<', at), close = dom.find('>', at);
    const std::string tag = dom.substr(open + 1, close - open - 1);
    const std::size_t end = dom.find('<', close);
    out.push_back({attributeOf(tag, "data-summary-path"), attributeOf(tag, "data-run"),
                   htmlUnescape(dom.substr(close + 1, end - close - 1))});
  }
  return out;
}

namespace {

/** The number a cell starts with ("13.24 dB re 1 µm" → 13.24). **/
bool leadingNumber(const std::string& text, double& v) {
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return end != text.c_str();
}

std::string compareScalar(const Json& want, const std::string& shown) {
  if (want.is_number()) {
    double v = 0;
    if (!leadingNumber(shown, v)) return "shows '" + shown + "', not a number";
    const double w = want.get<double>();
    // The page shows at least 4 significant digits.
    if (std::abs(v - w) > 1e-3 * std::abs(w) + 1e-300)
      return "shows " + shown + ", summary.json has " + want.dump();
    return "";
  }
  if (want.is_string())
    return shown == want.get<std::string>()
               ? ""
               : "shows '" + shown + "', summary.json has " + want.dump();
  if (want.is_null()) return shown == "none" ? "" : "shows '" + shown + "' for null";
  if (want.is_boolean())
    return shown == (want.get<bool>() ? "true" : "false")
               ? ""
               : "shows '" + shown + "' for " + want.dump();
  return "unexpected value " + want.dump();
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, separator)) {
    while (!item.empty() && item.front() == ' ') item.erase(item.begin());
    parts.push_back(item);
  }
  return parts;
}

/** A list as the page shows it: "1, 2, 3", or of lists "1, 2; 3, 4". **/
std::string compareList(const Json& want, const std::string& text, const std::string& path) {
  const bool nested = want.front().is_array();
  const std::vector<std::string> parts = split(text, nested ? ';' : ',');
  if (parts.size() != want.size())
    return path + ": shows " + std::to_string(parts.size()) + " items, summary.json has " +
           std::to_string(want.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string at = path + "/" + std::to_string(i);
    const std::string why = nested ? (want[i].empty() ? "" : compareList(want[i], parts[i], at))
                                   : compareScalar(want[i], parts[i]);
    if (!why.empty()) return nested ? why : at + ": " + why;
  }
  return "";
}

}  // namespace

std::string compareWithSummary(const Json& summary, const ShownValue& s) {
  const Json::json_pointer p(s.path);
  if (!summary.contains(p)) return s.path + ": not in summary.json";
  const Json& want = summary.at(p);
  if (!want.is_array()) {
    const std::string why = compareScalar(want, s.text);
    return why.empty() ? "" : s.path + ": " + why;
  }
  if (want.empty()) return s.text == "none" ? "" : s.path + ": shows '" + s.text + "' for []";
  return compareList(want, s.text, s.path);
}

Json chartSpecs(const std::string& html) {
  const std::string marker = "<script type=\"application/json\" id=\"polywear-charts\">";
  const std::size_t at = html.find(marker);
  if (at == std::string::npos) return Json();
  const std::size_t start = at + marker.size(), end = html.find("</script>", start);
  return Json::parse(html.substr(start, end - start));
}

}  // namespace polywear::test
