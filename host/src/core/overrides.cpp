#include "core/overrides.h"

#include <algorithm>
#include <cctype>

#include "core/errors.h"

namespace polywear {

std::vector<std::string> splitConfigPath(const std::string& path) {
  std::vector<std::string> keys;
  std::string cur;
  const bool pointer = !path.empty() && path[0] == '/';
  for (std::size_t i = pointer ? 1 : 0; i < path.size(); ++i) {
    const char c = path[i];
    if ((pointer && c == '/') || (!pointer && (c == '.' || c == '[' || c == ']'))) {
      if (!cur.empty()) keys.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) keys.push_back(cur);
  return keys;
}

void applyOverride(Json& config, const std::string& assignment) {
  // Text that is not UTF-8 would be stored as a JSON string that cannot be written
  // (resolved.json) or shown in a message later: refuse it here.
  try {
    (void)Json(assignment).dump();
  } catch (const Json::type_error&) {
    throw InputError(
        "", {{"--set " + Json(assignment).dump(-1, ' ', false, Json::error_handler_t::replace),
              "not valid UTF-8 text"}});
  }
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("",
                     {{"--set " + assignment, "expected KEY=VALUE, e.g. evolution.iterations=3"}});
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  Json value;
  try {
    value = Json::parse(text);
  } catch (const std::exception&) {
    value = text;
  }
  const auto keys = splitConfigPath(key);
  if (keys.empty()) throw InputError("", {{"--set " + assignment, "empty key"}});
  Json* node = &config;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string& k = keys[i];
    const bool last = i + 1 == keys.size();
    const bool index = !k.empty() && std::all_of(k.begin(), k.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c));
    });
    if (node->is_array() && index) {
      // Compared as text first: an index too long for an integer is past the end too.
      const std::string size = std::to_string(node->size());
      const std::string digits = k.substr(std::min(k.find_first_not_of('0'), k.size() - 1));
      if (digits.size() > size.size() || (digits.size() == size.size() && digits >= size))
        throw InputError(
            "", {{"--set " + assignment,
                  "index " + k + " is past the end of a list of " + std::to_string(node->size())}});
      const std::size_t n = std::stoul(digits);
      if (n >= node->size())
        throw InputError(
            "", {{"--set " + assignment,
                  "index " + k + " is past the end of a list of " + std::to_string(node->size())}});
      node = &(*node)[n];
    } else {
      if (node->is_null()) *node = Json::object();
      if (!node->is_object())
        throw InputError(
            "", {{"--set " + assignment, "'" + k + "' is inside a value that is not an object"}});
      if (!node->contains(k) && !last) (*node)[k] = Json::object();
      node = &(*node)[k];
    }
    if (last) *node = value;
  }
}

}  // namespace polywear
