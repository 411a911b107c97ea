/** @file
The binary contract between polywear and a plug-in library.

A plug-in library exports exactly one entry point, `polywear_plugin`, through
BOOST_DLL_ALIAS (see plugin_support.h for the macros that write it). The entry returns
a pointer to a static PluginDescriptor. The host reads `abi_version` and
`descriptor_size` first and trusts nothing else in the library until both match.

Nothing that crosses this boundary owns memory on the other side: strings are
NUL-terminated and belong to whoever handed them over, values are plain structs in SI
units, parameters travel as JSON text. A plug-in object is destroyed by the library that
made it (`destroy`), while that library is still loaded. **/
#pragma once

#include <cstddef>
#include <cstdint>

namespace polywear {

/** Version of everything in this SDK that has a binary layout: the descriptor, the
interfaces of contact.h, wear.h and excitation.h and the value structs of values.h.
Bump it for any change of layout or meaning; the host refuses other versions. **/
inline constexpr std::uint32_t kAbiVersion = 1;

/** The symbol (a BOOST_DLL_ALIAS name) every plug-in library exports. **/
#define POLYWEAR_PLUGIN_ENTRY_NAME "polywear_plugin"

enum class PluginKind : std::uint32_t { Contact = 1, Wear = 2, Excitation = 3 };

/** Lower-case name of a kind, as used in experiment files and messages. **/
constexpr const char* kindName(PluginKind kind) {
  switch (kind) {
    case PluginKind::Contact:
      return "contact";
    case PluginKind::Wear:
      return "wear";
    case PluginKind::Excitation:
      return "excitation";
  }
  return "unknown";
}

/** Base of every plug-in object. Methods of the interfaces never throw: they return
false and leave a message here instead. **/
class PluginObject {
 public:
  /** Message of the last failed call; valid until the next call on this object. **/
  virtual const char* lastError() const noexcept = 0;

 protected:
  // Objects are destroyed through PluginDescriptor::destroy, never by the host.
  ~PluginObject() = default;
};

/** Static description of one plug-in. Field order is part of the ABI; the first two
fields never move. **/
struct PluginDescriptor {
  std::uint32_t abi_version;      ///< must equal kAbiVersion of the host
  std::uint32_t descriptor_size;  ///< sizeof(PluginDescriptor) as the plug-in saw it
  PluginKind kind;
  const char* name;     ///< unique among plug-ins of all kinds, [a-z0-9_]+
  const char* version;  ///< version of the model implementation, e.g. "1.0.0"
  const char* summary;  ///< one line for `polywear plugins`
  /** Parameter schema, JSON text: {"type":"object","properties":{...}}; each
  property has type, default, range (minimum/maximum/exclusiveMinimum/
  exclusiveMaximum), unit and description. **/
  const char* parameter_schema_json;
  /** Makes the model from its parameters (JSON text, defaults filled in and ranges
  checked by the host). Returns the object (a ContactModel*, WearModel* or
  Excitation* according to `kind`), or nullptr after writing a NUL-terminated
  message of at most error_size bytes into error. **/
  void* (*create)(const char* params_json, char* error, std::size_t error_size) noexcept;
  /** Destroys an object made by create. **/
  void (*destroy)(void* object) noexcept;
};

/** Signature of the exported entry point. **/
using PluginEntry = const PluginDescriptor*();

}  // namespace polywear
