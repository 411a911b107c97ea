/** @file
Strict validation of configuration against a schema, with defaults filled in.

The schema language is a small, documented subset of JSON Schema, shared by the host's
own configuration and by every plug-in's parameter schema:

    type              "number" | "integer" | "string" | "boolean" | "object" | "array",
                      or a list of those
    default           value filled in when the key is absent
    minimum, maximum  inclusive bounds;  exclusiveMinimum, exclusiveMaximum: strict
    enum              list of allowed values
    unit              unit of a number (also in the key name: "mass_kg")
    description       one line for users
    properties        object members; unknown keys are errors
    required          list of member names that must be present
    additionalProperties  true, or a schema for members not in properties
    items, minItems, maxItems   array elements and their count
    format: "file"    a path; resolved against the configuration's folders, must exist
    x-plugin          "contact" | "wear" | "excitation": a {plugin, params} section
    x-file-or-object  a string here names a JSON file holding the object
    x-optional        an object section that is not filled in when absent
    x-removed         a key no longer accepted; the value says why (and what instead)

Every problem is collected with its JSON pointer; nothing stops at the first one. **/
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/json_io.h"

namespace polywear {

struct SchemaContext {
  /** Folders a relative file path is looked up in, in order. **/
  std::vector<std::filesystem::path> search_dirs;
  /** Validates a section that carries "x-plugin" (kind name given); set by the host. **/
  std::function<void(const std::string& kind, Json& section, const std::string& path,
                     Diagnostics& diag, const SchemaContext& ctx)>
      plugin_section;
};

/** Validates `value` at JSON pointer `path` against `schema`, filling defaults. **/
void validateSchema(const Json& schema, Json& value, const std::string& path, Diagnostics& diag,
                    const SchemaContext& ctx);

/** Fills in the defaults of `schema` that `value` leaves out, as validateSchema does,
without checking anything: what the plug-in host hands a plug-in it creates, so that a
plug-in reads its parameters without defaults of its own. **/
void fillSchemaDefaults(const Json& schema, Json& value);

/** Resolves a relative file path against ctx.search_dirs; empty if not found. **/
std::filesystem::path resolveInputFile(const std::string& name, const SchemaContext& ctx);

/** "(0, inf) Pa" style description of the range of a number schema; empty if none. **/
std::string describeRange(const Json& schema);

/** Parses a schema given as JSON text (plug-in schemas); throws std::invalid_argument
when the text is not a schema of the language above. **/
Json parseSchemaText(const std::string& text);

/** Checks that a schema only uses the keywords above, with values of the right type. **/
void checkSchema(const Json& schema, const std::string& path, Diagnostics& diag);

}  // namespace polywear
