#include "core/schema.h"

#include <cmath>
#include <set>

#include "core/text.h"

namespace polywear {
namespace fs = std::filesystem;

namespace {

std::string typeOf(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return "boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
      return "integer";
    case Json::value_t::number_float:
      return "number";
    case Json::value_t::string:
      return "string";
    case Json::value_t::array:
      return "array";
    case Json::value_t::object:
      return "object";
    default:
      return "value";
  }
}

std::string shortValue(const Json& v) {
  std::string s = v.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

bool matchesType(const std::string& type, const Json& v) {
  if (type == "number") return v.is_number();
  if (type == "integer") {
    if (v.is_number_integer()) return true;
    if (v.is_number_float()) {
      const double d = v.get<double>();
      return std::isfinite(d) && std::floor(d) == d && std::abs(d) < 9.0e15;
    }
    return false;
  }
  if (type == "string") return v.is_string();
  if (type == "boolean") return v.is_boolean();
  if (type == "object") return v.is_object();
  if (type == "array") return v.is_array();
  if (type == "null") return v.is_null();
  return false;
}

std::vector<std::string> typesOf(const Json& schema) {
  std::vector<std::string> types;
  if (!schema.contains("type")) return types;
  const Json& t = schema["type"];
  if (t.is_string()) types.push_back(t.get<std::string>());
  if (t.is_array())
    for (const Json& e : t) types.push_back(e.get<std::string>());
  return types;
}

std::string childPath(const std::string& path, const std::string& key) {
  return path + "/" + key;
}

bool hasRequiredAnywhere(const Json& schema) {
  if (schema.contains("required") && !schema["required"].empty()) return true;
  if (schema.contains("properties"))
    for (const auto& [k, sub] : schema["properties"].items()) {
      (void)k;
      const auto types = typesOf(sub);
      const bool is_object = types.size() == 1 && types[0] == "object";
      if (is_object && !sub.contains("default") && !sub.value("x-optional", false) &&
          hasRequiredAnywhere(sub))
        return true;
    }
  return false;
}

/** A left-out object section that its defaults alone complete: filled in as {}. **/
bool completableFromDefaults(const Json& sub) {
  const auto types = typesOf(sub);
  return types.size() == 1 && types[0] == "object" && !sub.value("x-optional", false) &&
         !sub.contains("x-plugin") && !hasRequiredAnywhere(sub);
}

void checkNumber(const Json& schema, const Json& v, const std::string& path, Diagnostics& diag) {
  const double x = v.get<double>();
  const std::string unit = schema.value("unit", "");
  auto fail = [&] {
    diag.add(path, "got " + formatNumber(x) + (unit.empty() ? "" : " " + unit) +
                       ", allowed range " + describeRange(schema));
  };
  if (!std::isfinite(x)) {
    diag.add(path, "must be a finite number, got " + shortValue(v));
    return;
  }
  if (schema.contains("minimum") && x < schema["minimum"].get<double>()) return fail();
  if (schema.contains("maximum") && x > schema["maximum"].get<double>()) return fail();
  if (schema.contains("exclusiveMinimum") && x <= schema["exclusiveMinimum"].get<double>())
    return fail();
  if (schema.contains("exclusiveMaximum") && x >= schema["exclusiveMaximum"].get<double>())
    return fail();
}

void checkEnum(const Json& schema, const Json& v, const std::string& path, Diagnostics& diag) {
  if (!schema.contains("enum")) return;
  std::vector<std::string> names;
  for (const Json& e : schema["enum"]) {
    if (e == v) return;
    names.push_back(e.is_string() ? e.get<std::string>() : e.dump());
  }
  std::string msg = "got " + shortValue(v) + ", allowed: " + join(names, ", ");
  if (v.is_string()) {
    const std::string near = closestMatch(v.get<std::string>(), names);
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
  }
  diag.add(path, msg);
}

void validateObject(const Json& schema, Json& v, const std::string& path, Diagnostics& diag,
                    const SchemaContext& ctx) {
  const Json empty = Json::object();
  const Json& props = schema.contains("properties") ? schema["properties"] : empty;
  const Json* additional =
      schema.contains("additionalProperties") ? &schema["additionalProperties"] : nullptr;
  std::vector<std::string> names;
  for (const auto& [k, sub] : props.items())
    if (!sub.contains("x-removed")) names.push_back(k);
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string& key = it.key();
    if (props.contains(key)) {
      validateSchema(props[key], it.value(), childPath(path, key), diag, ctx);
    } else if (additional && additional->is_object()) {
      validateSchema(*additional, it.value(), childPath(path, key), diag, ctx);
    } else if (!(additional && additional->is_boolean() && additional->get<bool>())) {
      const std::string near = closestMatch(key, names);
      diag.add(childPath(path, key), near.empty()
                                         ? "unknown key; allowed keys: " + join(names, ", ")
                                         : "unknown key; did you mean '" + near + "'?");
    }
  }
  std::set<std::string> required;
  if (schema.contains("required"))
    for (const Json& r : schema["required"]) required.insert(r.get<std::string>());
  for (const std::string& r : required) {
    if (v.contains(r)) continue;
    std::string msg = "missing required key '" + r + "'";
    if (props.contains(r)) {
      const Json& sub = props[r];
      const auto types = typesOf(sub);
      std::string what;
      if (!types.empty()) what = join(types, " or ");
      if (sub.contains("unit")) what += " in " + sub["unit"].get<std::string>();
      if (sub.contains("description"))
        what += (what.empty() ? "" : ": ") + sub["description"].get<std::string>();
      if (!what.empty()) msg += " (" + what + ")";
    }
    diag.add(path.empty() ? "/" : path, msg);
  }
  // Defaults: plain values, and object sections that can be completed from defaults.
  for (const auto& [k, sub] : props.items()) {
    if (v.contains(k) || required.count(k)) continue;
    if (sub.contains("default")) {
      Json value = sub["default"];
      validateSchema(sub, value, childPath(path, k), diag, ctx);
      v[k] = value;
      continue;
    }
    if (completableFromDefaults(sub)) {
      Json value = Json::object();
      validateSchema(sub, value, childPath(path, k), diag, ctx);
      v[k] = value;
    }
  }
}

}  // namespace

void fillSchemaDefaults(const Json& schema, Json& v) {
  if (v.is_array() && schema.contains("items")) {
    for (Json& e : v) fillSchemaDefaults(schema["items"], e);
    return;
  }
  if (!v.is_object() || !schema.contains("properties")) return;
  std::set<std::string> required;
  if (schema.contains("required"))
    for (const Json& r : schema["required"]) required.insert(r.get<std::string>());
  for (const auto& [k, sub] : schema["properties"].items()) {
    if (v.contains(k)) {
      fillSchemaDefaults(sub, v[k]);
      continue;
    }
    if (required.count(k)) continue;
    if (sub.contains("default")) {
      v[k] = sub["default"];
      fillSchemaDefaults(sub, v[k]);
      continue;
    }
    if (completableFromDefaults(sub)) {
      Json value = Json::object();
      fillSchemaDefaults(sub, value);
      v[k] = value;
    }
  }
}

void validateSchema(const Json& schema, Json& v, const std::string& path, Diagnostics& diag,
                    const SchemaContext& ctx) {
  if (schema.contains("x-removed")) {
    diag.add(path, "no longer accepted: " + schema["x-removed"].get<std::string>());
    return;
  }
  if (schema.value("x-file-or-object", false) && v.is_string()) {
    const std::string name = v.get<std::string>();
    const fs::path file = resolveInputFile(name, ctx);
    if (file.empty()) {
      diag.add(path, "file not found: " + name);
      return;
    }
    try {
      v = readJsonFile(file);
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.items()) diag.add(path, d.str());
      return;
    }
    SchemaContext inner = ctx;
    inner.search_dirs.insert(inner.search_dirs.begin(), file.parent_path());
    Diagnostics local;
    validateSchema(schema, v, path, local, inner);
    for (const Diagnostic& d : local.items())
      diag.add(d.where, d.message + " (in " + file.string() + ")");
    return;
  }
  const auto types = typesOf(schema);
  if (!types.empty()) {
    bool ok = false;
    for (const std::string& t : types) ok = ok || matchesType(t, v);
    if (!ok) {
      diag.add(path,
               "expected " + join(types, " or ") + ", got " + typeOf(v) + " " + shortValue(v));
      return;
    }
    // Integral floats given for integers are stored as integers.
    if (v.is_number_float() && std::find(types.begin(), types.end(), "integer") != types.end() &&
        std::find(types.begin(), types.end(), "number") == types.end())
      v = static_cast<std::int64_t>(v.get<double>());
  }
  if (schema.contains("x-plugin") && v.is_object()) {
    if (ctx.plugin_section)
      ctx.plugin_section(schema["x-plugin"].get<std::string>(), v, path, diag, ctx);
    return;
  }
  checkEnum(schema, v, path, diag);
  if (v.is_number()) checkNumber(schema, v, path, diag);
  if (v.is_string()) {
    if (schema.contains("minLength") &&
        v.get<std::string>().size() < schema["minLength"].get<std::size_t>())
      diag.add(path, "must not be empty");
    if (schema.value("format", "") == "file") {
      const std::string name = v.get<std::string>();
      const fs::path file = resolveInputFile(name, ctx);
      if (file.empty())
        diag.add(path, "file not found: " + name);
      else
        v = file.string();
    }
  }
  if (v.is_array()) {
    if (schema.contains("minItems") && v.size() < schema["minItems"].get<std::size_t>())
      diag.add(path, "needs at least " + std::to_string(schema["minItems"].get<std::size_t>()) +
                         " entries, got " + std::to_string(v.size()));
    if (schema.contains("maxItems") && v.size() > schema["maxItems"].get<std::size_t>())
      diag.add(path, "allows at most " + std::to_string(schema["maxItems"].get<std::size_t>()) +
                         " entries, got " + std::to_string(v.size()));
    if (schema.contains("items"))
      for (std::size_t i = 0; i < v.size(); ++i)
        validateSchema(schema["items"], v[i], childPath(path, std::to_string(i)), diag, ctx);
  }
  if (v.is_object()) validateObject(schema, v, path, diag, ctx);
}

fs::path resolveInputFile(const std::string& name, const SchemaContext& ctx) {
  if (name.empty()) return {};
  std::error_code ec;
  const fs::path p(name);
  if (p.is_absolute()) return fs::is_regular_file(p, ec) ? p : fs::path();
  for (const fs::path& dir : ctx.search_dirs) {
    const fs::path candidate = dir / p;
    if (fs::is_regular_file(candidate, ec)) return fs::weakly_canonical(candidate, ec);
  }
  if (fs::is_regular_file(p, ec)) return fs::absolute(p, ec);
  return {};
}

std::string describeRange(const Json& schema) {
  const bool has_lo = schema.contains("minimum") || schema.contains("exclusiveMinimum");
  const bool has_hi = schema.contains("maximum") || schema.contains("exclusiveMaximum");
  if (!has_lo && !has_hi) return "";
  std::string s;
  if (schema.contains("exclusiveMinimum"))
    s = "(" + formatNumber(schema["exclusiveMinimum"].get<double>());
  else if (schema.contains("minimum"))
    s = "[" + formatNumber(schema["minimum"].get<double>());
  else
    s = "(-inf";
  s += ", ";
  if (schema.contains("exclusiveMaximum"))
    s += formatNumber(schema["exclusiveMaximum"].get<double>()) + ")";
  else if (schema.contains("maximum"))
    s += formatNumber(schema["maximum"].get<double>()) + "]";
  else
    s += "inf)";
  if (schema.contains("unit")) s += " " + schema["unit"].get<std::string>();
  return s;
}

void checkSchema(const Json& schema, const std::string& path, Diagnostics& diag) {
  static const std::set<std::string> keywords = {"type",
                                                 "default",
                                                 "minimum",
                                                 "maximum",
                                                 "exclusiveMinimum",
                                                 "exclusiveMaximum",
                                                 "enum",
                                                 "unit",
                                                 "description",
                                                 "properties",
                                                 "required",
                                                 "additionalProperties",
                                                 "items",
                                                 "minItems",
                                                 "maxItems",
                                                 "format",
                                                 "x-plugin",
                                                 "x-file-or-object",
                                                 "x-optional",
                                                 "x-removed",
                                                 "minLength",
                                                 "title"};
  if (!schema.is_object()) {
    diag.add(path, "a schema must be an object");
    return;
  }
  for (const auto& [k, v] : schema.items()) {
    if (!keywords.count(k)) {
      diag.add(path, "unknown schema keyword '" + k + "'");
      continue;
    }
    if ((k == "minimum" || k == "maximum" || k == "exclusiveMinimum" || k == "exclusiveMaximum") &&
        !v.is_number())
      diag.add(path + "/" + k, "must be a number");
    if (k == "properties") {
      if (!v.is_object()) {
        diag.add(path + "/properties", "must be an object");
        continue;
      }
      for (const auto& [name, sub] : v.items())
        checkSchema(sub, path + "/properties/" + name, diag);
    }
    if (k == "items") checkSchema(v, path + "/items", diag);
    if (k == "x-removed" && !v.is_string()) diag.add(path + "/x-removed", "must be a string");
    if (k == "type") {
      for (const std::string& t : typesOf(schema))
        if (t != "number" && t != "integer" && t != "string" && t != "boolean" && t != "object" &&
            t != "array" && t != "null")
          diag.add(path + "/type", "unknown type '" + t + "'");
    }
  }
}

Json parseSchemaText(const std::string& text) {
  Json schema;
  try {
    schema = Json::parse(text);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("parameter schema is not valid JSON: ") + e.what());
  }
  Diagnostics diag;
  checkSchema(schema, "", diag);
  if (!diag.empty()) {
    std::string msg = "parameter schema is not valid:";
    for (const Diagnostic& d : diag.items()) msg += " " + d.str() + ";";
    throw std::invalid_argument(msg);
  }
  return schema;
}

}  // namespace polywear
