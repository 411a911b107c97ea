/** @file
The declaration of a configuration section: every parameter once, with its key, the
member of the C++ struct it fills, its default, range, unit and description. The one
declaration gives the section's schema (the language of core/schema.h), the defaults
and the filling of the struct, so that these cannot disagree and no reading code holds
a default of its own.

    ParameterTable<SuspensionParams> t;
    t.add("preload_N", &SuspensionParams::preload_N).min(0).unit("N").required()
        .describe("vertical preload on each axle end");
    t.add("damping_vertical_N_s_per_m", &SuspensionParams::damping_vertical_N_s_per_m)
        .min(0).def(4.0e4).unit("N s/m").describe("primary vertical damping");
    Json schema = t.schema();                        // {"type": "object", "properties": ...}
    SuspensionParams p = t.fill(validated_section);  // every member set

A member is named by a pointer to member or by a function returning a reference to it
(a member of a member). Its JSON type follows from its C++ type: double is a number,
the integer types an integer, bool a boolean, std::string a string, arrays and vectors
of double an array of numbers. `convert` declares a key whose value is converted on the
way in (degrees to a slope, km/h to m/s), `choice` a string that selects an enumerator,
`section` a nested object with a table of its own (`optionalSection` one that may be
left out, into a std::optional), `other` a key whose schema is given
as it is and which the caller reads itself (plug-in sections), `removed` a key that is
no longer accepted, with the reason.

fill() sets every member the table declares: from the section where the key is given,
else from the declaration's default (a nested section left out gets its own defaults),
so it gives the same struct for a validated section and for one that was not. **/
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/json_io.h"

namespace polywear {

namespace detail {

template <class T>
struct IsDoubleSequence : std::false_type {};
template <std::size_t N>
struct IsDoubleSequence<std::array<double, N>> : std::true_type {};
template <>
struct IsDoubleSequence<std::vector<double>> : std::true_type {};

/** The schema type of a member of C++ type T. **/
template <class T>
Json schemaTypeOf() {
  if constexpr (std::is_same_v<T, bool>) {
    return {{"type", "boolean"}};
  } else if constexpr (std::is_integral_v<T>) {
    return {{"type", "integer"}};
  } else if constexpr (std::is_floating_point_v<T>) {
    return {{"type", "number"}};
  } else if constexpr (std::is_same_v<T, std::string>) {
    return {{"type", "string"}};
  } else {
    static_assert(IsDoubleSequence<T>::value, "no schema type for this member type");
    return {{"type", "array"}, {"items", {{"type", "number"}}}};
  }
}

}  // namespace detail

template <class S>
class ParameterTable {
  template <class M>
  using MemberType = std::remove_reference_t<std::invoke_result_t<M, S&>>;

 public:
  /** One parameter seen from the struct: what a test walks to compare every default
  with the value that reaches the struct. **/
  struct Leaf {
    std::string path;  ///< JSON pointer below the section, "/table/roll_points"
    Json schema;
    /** The member's value, as JSON (an enumerator as its name). **/
    std::function<Json(const S&)> read;
    /** What a value of the key becomes in the member (after any conversion), as JSON. **/
    std::function<Json(const Json&)> member_value_of;
  };

  class Parameter {
   public:
    /** The value filled in when the key is left out. **/
    Parameter& def(Json value) {
      schema_["default"] = std::move(value);
      return *this;
    }
    Parameter& min(double v) { return keyword("minimum", v); }
    Parameter& max(double v) { return keyword("maximum", v); }
    /** Strict lower bound (exclusiveMinimum). **/
    Parameter& above(double v) { return keyword("exclusiveMinimum", v); }
    /** Strict upper bound (exclusiveMaximum). **/
    Parameter& below(double v) { return keyword("exclusiveMaximum", v); }
    Parameter& unit(std::string u) { return keyword("unit", std::move(u)); }
    Parameter& describe(std::string d) { return keyword("description", std::move(d)); }
    /** The key must be given: no default. **/
    Parameter& required() {
      required_ = true;
      return *this;
    }
    /** Any other keyword of the schema language (enum, minItems, format, x-optional). **/
    Parameter& keyword(const std::string& name, Json value) {
      schema_[name] = std::move(value);
      return *this;
    }
    const std::string& key() const { return key_; }
    const Json& schema() const { return schema_; }

   private:
    friend class ParameterTable;
    std::string key_;
    Json schema_;
    bool required_ = false;
    bool section_ = false;
    std::function<void(const Json&, S&)> set_;
    std::function<Json(const S&)> read_;
    std::function<std::vector<Leaf>()> leaves_;
  };

  ParameterTable() = default;
  explicit ParameterTable(std::string description) : description_(std::move(description)) {}

  /** A member (pointer to member, or function S& → T&), its JSON type from T. **/
  template <class M>
  Parameter& add(const std::string& key, M member) {
    using T = MemberType<M>;
    Parameter& p = push(key, detail::schemaTypeOf<T>());
    p.set_ = [member](const Json& v, S& s) { std::invoke(member, s) = v.get<T>(); };
    p.read_ = [member](const S& s) { return Json(std::invoke(member, const_cast<S&>(s))); };
    return p;
  }

  /** A member whose key holds a value of type A (JSON side) that `convert` turns into
  the member's value: degrees into a slope, millimetres into metres. The default and
  the range are in the key's unit. **/
  template <class A, class M, class F>
  Parameter& convert(const std::string& key, M member, F convert) {
    Parameter& p = push(key, detail::schemaTypeOf<A>());
    p.set_ = [member, convert](const Json& v, S& s) {
      std::invoke(member, s) = convert(v.get<A>());
    };
    p.read_ = [member](const S& s) { return Json(std::invoke(member, const_cast<S&>(s))); };
    return p;
  }

  /** A string key that selects the enumerator of `names` it names. **/
  template <class M>
  Parameter& choice(const std::string& key, M member,
                    std::vector<std::pair<std::string, MemberType<M>>> names) {
    using T = MemberType<M>;
    Json list = Json::array();
    for (const auto& n : names) list.push_back(n.first);
    Parameter& p = push(key, {{"type", "string"}, {"enum", list}});
    auto table = std::make_shared<const std::vector<std::pair<std::string, T>>>(std::move(names));
    p.set_ = [member, table](const Json& v, S& s) {
      const std::string name = v.get<std::string>();
      for (const auto& n : *table)
        if (n.first == name) std::invoke(member, s) = n.second;
    };
    p.read_ = [member, table](const S& s) {
      const T value = std::invoke(member, const_cast<S&>(s));
      for (const auto& n : *table)
        if (n.second == value) return Json(n.first);
      return Json();
    };
    return p;
  }

  /** A nested object filled by its own table; left out, it gets the table's defaults
  (unless it is marked x-optional, which leaves the member as it is). **/
  template <class M, class T = MemberType<M>>
  Parameter& section(const std::string& key, M member, const ParameterTable<T>& table) {
    Parameter& p = push(key, table.schema());
    p.section_ = true;
    auto inner = std::make_shared<const ParameterTable<T>>(table);
    p.set_ = [member, inner](const Json& v, S& s) { inner->fill(v, std::invoke(member, s)); };
    p.leaves_ = [member, inner] {
      std::vector<Leaf> out;
      for (const typename ParameterTable<T>::Leaf& l : inner->leaves()) {
        auto read = l.read;
        out.push_back({l.path, l.schema,
                       [member, read](const S& s) {
                         return read(std::invoke(member, const_cast<S&>(s)));
                       },
                       l.member_value_of});
      }
      return out;
    };
    return p;
  }

  /** An object that may be left out (x-optional): the member, a std::optional, is
empty then, and holds the object filled by `table` when the key is given. **/
  template <class M, class T = typename MemberType<M>::value_type>
  Parameter& optionalSection(const std::string& key, M member, const ParameterTable<T>& table) {
    Json schema = table.schema();
    schema["x-optional"] = true;
    Parameter& p = push(key, std::move(schema));
    auto inner = std::make_shared<const ParameterTable<T>>(table);
    p.set_ = [member, inner](const Json& v, S& s) {
      auto& optional = std::invoke(member, s);
      optional.emplace();
      inner->fill(v, *optional);
    };
    return p;
  }

  /** A key with the schema given as it is, read by the caller (plug-in sections, the
  profiles of a geometry). **/
  Parameter& other(const std::string& key, Json schema) { return push(key, std::move(schema)); }

  /** A key that is no longer accepted: a section that gives it is refused with `why`. **/
  Parameter& removed(const std::string& key, const std::string& why) {
    return push(key, {{"x-removed", why}});
  }

  ParameterTable& describe(std::string d) {
    description_ = std::move(d);
    return *this;
  }

  /** The section's schema: an object with the declared properties, in order. **/
  Json schema() const {
    Json s = {{"type", "object"}};
    if (!description_.empty()) s["description"] = description_;
    Json props = Json::object(), required = Json::array();
    for (const Parameter& p : params_) {
      props[p.key_] = p.schema_;
      if (p.required_) required.push_back(p.key_);
    }
    s["properties"] = props;
    if (!required.empty()) s["required"] = required;
    return s;
  }

  /** Sets every declared member of `out` from `section` or from the defaults. **/
  void fill(const Json& section, S& out) const {
    const bool given = section.is_object();
    for (const Parameter& p : params_) {
      if (!p.set_) continue;
      if (given && section.contains(p.key_))
        p.set_(section[p.key_], out);
      else if (p.schema_.contains("default"))
        p.set_(p.schema_["default"], out);
      else if (p.section_ && !p.schema_.value("x-optional", false))
        p.set_(Json::object(), out);
    }
  }
  S fill(const Json& section) const {
    S s{};
    fill(section, s);
    return s;
  }
  /** The struct of a section that gives nothing: every default (a required member is
  left value-initialised). **/
  S defaults() const { return fill(Json::object()); }

  /** Every parameter that fills a member, nested sections walked, in order. **/
  std::vector<Leaf> leaves() const {
    std::vector<Leaf> out;
    for (const Parameter& p : params_) {
      if (p.leaves_) {
        for (Leaf l : p.leaves_()) {
          l.path = "/" + p.key_ + l.path;
          out.push_back(std::move(l));
        }
      } else if (p.read_) {
        auto set = p.set_;
        auto read = p.read_;
        out.push_back({"/" + p.key_, p.schema_, read, [set, read](const Json& v) {
                         S s{};
                         set(v, s);
                         return read(s);
                       }});
      }
    }
    return out;
  }

  const std::deque<Parameter>& parameters() const { return params_; }

 private:
  Parameter& push(const std::string& key, Json schema) {
    Parameter p;
    p.key_ = key;
    p.schema_ = std::move(schema);
    params_.push_back(std::move(p));
    return params_.back();
  }

  std::string description_;
  std::deque<Parameter> params_;  ///< a deque: a Parameter& stays valid as more are added
};

}  // namespace polywear
