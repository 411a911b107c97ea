/** @file
Discovery, checking and instantiation of plug-in libraries (Boost.DLL).

Libraries are loaded once and stay loaded for the life of the process, so every
object a plug-in made is destroyed while its code is still mapped. A library is
trusted only after its ABI version and descriptor size match this host. **/
#pragma once

#include <deque>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/json_io.h"
#include "core/schema.h"
#include "polywear/contact.h"
#include "polywear/excitation.h"
#include "polywear/plugin.h"
#include "polywear/wear.h"

namespace polywear {

/** A plug-in that passed the checks. **/
struct PluginInfo {
  PluginKind kind = PluginKind::Contact;
  std::string name;
  std::string version;
  std::string summary;
  std::filesystem::path file;
  Json schema;  ///< parsed parameter schema
  const PluginDescriptor* descriptor = nullptr;
};

/** A library the host refused, and why. **/
struct PluginRefusal {
  std::filesystem::path file;
  std::string reason;
};

/** A plug-in call failed at run time: names the plug-in and its file. Exit status 3. **/
class PluginError : public RunError {
 public:
  PluginError(const PluginInfo& info, const std::string& call, const std::string& message);
};

/** Owns one plug-in object and destroys it through its library. **/
template <class I>
class PluginObjectHandle {
 public:
  PluginObjectHandle() = default;
  PluginObjectHandle(const PluginInfo* info, I* object) : info_(info), object_(object) {}
  PluginObjectHandle(PluginObjectHandle&& o) noexcept : info_(o.info_), object_(o.object_) {
    o.object_ = nullptr;
  }
  PluginObjectHandle& operator=(PluginObjectHandle&& o) noexcept {
    if (this != &o) {
      reset();
      info_ = o.info_;
      object_ = o.object_;
      o.object_ = nullptr;
    }
    return *this;
  }
  PluginObjectHandle(const PluginObjectHandle&) = delete;
  PluginObjectHandle& operator=(const PluginObjectHandle&) = delete;
  ~PluginObjectHandle() { reset(); }

  I* get() const { return object_; }
  I* operator->() const { return object_; }
  explicit operator bool() const { return object_ != nullptr; }
  const PluginInfo& info() const { return *info_; }

  /** Throws PluginError naming the plug-in when a call returned false. **/
  void check(bool ok, const char* call) const {
    if (!ok) throw PluginError(*info_, call, object_->lastError());
  }

 private:
  void reset() {
    if (object_) info_->descriptor->destroy(static_cast<void*>(object_));
    object_ = nullptr;
  }
  const PluginInfo* info_ = nullptr;
  I* object_ = nullptr;
};

using ContactHandle = PluginObjectHandle<ContactModel>;
using WearHandle = PluginObjectHandle<WearModel>;
using ExcitationHandle = PluginObjectHandle<Excitation>;

class PluginHost {
 public:
  /** Loads every library in the given folders (see pluginSearchPath). **/
  explicit PluginHost(const std::vector<std::filesystem::path>& search_dirs);

  /** Loads one library file; returns false and records a refusal if it is not a good
  plug-in. A file already loaded (same canonical path) is a no-op. **/
  bool load(const std::filesystem::path& file);

  const std::deque<PluginInfo>& plugins() const { return plugins_; }
  const std::vector<PluginRefusal>& refusals() const { return refusals_; }
  const std::vector<std::filesystem::path>& searchDirs() const { return dirs_; }

  /** The plug-in of that kind and name, or nullptr. **/
  const PluginInfo* find(PluginKind kind, const std::string& name) const;

  /** Like find, but an unknown or duplicated name is an InputError whose message lists
  the available names of that kind. **/
  const PluginInfo& require(PluginKind kind, const std::string& name,
                            const std::string& where) const;

  /** Names of the loaded plug-ins of one kind, sorted. **/
  std::vector<std::string> names(PluginKind kind) const;

  /** Validates a {plugin, params} section at `path` and fills in default parameters. **/
  void validateSection(PluginKind kind, Json& section, const std::string& path, Diagnostics& diag,
                       const SchemaContext& ctx) const;

  /** Instantiates a plug-in from a validated {plugin, params} section. A factory that
  refuses (returns an error) is an InputError naming the plug-in and its file. **/
  ContactHandle createContact(const Json& section) const;
  WearHandle createWear(const Json& section) const;
  ExcitationHandle createExcitation(const Json& section) const;

 private:
  void* create(PluginKind kind, const Json& section, const PluginInfo*& info) const;

  std::vector<std::filesystem::path> dirs_;
  std::deque<PluginInfo> plugins_;  // deque: handles keep pointers into it
  std::vector<PluginRefusal> refusals_;
  std::vector<std::filesystem::path> loaded_files_;
  /** Names provided by more than one library: name → the files. **/
  std::vector<std::pair<std::string, std::vector<std::filesystem::path>>> duplicates_;
};

/** "contact" / "wear" / "excitation" → kind; throws std::invalid_argument otherwise. **/
PluginKind pluginKindFromName(const std::string& name);

}  // namespace polywear
