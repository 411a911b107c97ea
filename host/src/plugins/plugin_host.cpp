#include "plugins/plugin_host.h"

#include <dlfcn.h>
#include <algorithm>
#include <boost/dll/shared_library.hpp>
#include <cctype>

#include "core/text.h"

namespace polywear {
namespace fs = std::filesystem;

namespace {
/** Libraries are never unloaded: plug-in objects and the strings of descriptors must
stay valid until the process ends. Deliberately not destroyed at exit. **/
std::vector<boost::dll::shared_library>& loadedLibraries() {
  static auto* libraries = new std::vector<boost::dll::shared_library>();
  return *libraries;
}

bool validName(const char* name) {
  if (name == nullptr || *name == '\0') return false;
  for (const char* p = name; *p; ++p)
    if (!(std::islower(static_cast<unsigned char>(*p)) ||
          std::isdigit(static_cast<unsigned char>(*p)) || *p == '_'))
      return false;
  return true;
}

bool validKind(PluginKind k) {
  return k == PluginKind::Contact || k == PluginKind::Wear || k == PluginKind::Excitation;
}
}  // namespace

PluginError::PluginError(const PluginInfo& info, const std::string& call,
                         const std::string& message)
    : RunError(std::string(kindName(info.kind)) + " plug-in '" + info.name + "' (" +
               info.file.string() + ") failed in " + call + ": " +
               (message.empty() ? "no message" : message)) {}

PluginKind pluginKindFromName(const std::string& name) {
  if (name == "contact") return PluginKind::Contact;
  if (name == "wear") return PluginKind::Wear;
  if (name == "excitation") return PluginKind::Excitation;
  throw std::invalid_argument("unknown plug-in kind '" + name + "'");
}

PluginHost::PluginHost(const std::vector<fs::path>& search_dirs) : dirs_(search_dirs) {
  for (const fs::path& dir : dirs_) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.is_regular_file(ec) && entry.path().extension() == ".so")
        files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) load(f);
  }
}

bool PluginHost::load(const fs::path& path) {
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(path, ec);
  if (std::find(loaded_files_.begin(), loaded_files_.end(), file) != loaded_files_.end())
    return true;
  loaded_files_.push_back(file);
  auto refuse = [&](const std::string& reason) {
    refusals_.push_back({file, reason});
    return false;
  };

  boost::dll::shared_library lib;
  boost::dll::fs::error_code load_ec;
  lib.load(file, boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local, load_ec);
  if (load_ec || !lib.is_loaded()) {
    const char* why = ::dlerror();
    return refuse("cannot load the library: " + std::string(why ? why : load_ec.message()));
  }
  if (!lib.has(POLYWEAR_PLUGIN_ENTRY_NAME))
    return refuse("no '" POLYWEAR_PLUGIN_ENTRY_NAME
                  "' entry point: not a polywear plug-in (declare it with POLYWEAR_CONTACT_PLUGIN, "
                  "POLYWEAR_WEAR_PLUGIN or POLYWEAR_EXCITATION_PLUGIN)");
  PluginEntry& entry = lib.get_alias<PluginEntry>(POLYWEAR_PLUGIN_ENTRY_NAME);
  const PluginDescriptor* d = entry();
  if (d == nullptr) return refuse("the entry point returned no descriptor");
  // The first two fields are the only ones whose place is guaranteed across versions.
  if (d->abi_version != kAbiVersion)
    return refuse("plug-in ABI version mismatch: expected " + std::to_string(kAbiVersion) +
                  ", found " + std::to_string(d->abi_version) +
                  " (rebuild the plug-in against this polywear SDK)");
  if (d->descriptor_size != sizeof(PluginDescriptor))
    return refuse("plug-in descriptor size mismatch: expected " +
                  std::to_string(sizeof(PluginDescriptor)) + " bytes, found " +
                  std::to_string(d->descriptor_size));
  if (!validName(d->name))
    return refuse("invalid plug-in name '" + std::string(d->name ? d->name : "") +
                  "' (use lower-case letters, digits and '_')");
  const std::string name = d->name;
  if (!validKind(d->kind))
    return refuse("plug-in '" + name + "' declares an unknown kind " +
                  std::to_string(static_cast<std::uint32_t>(d->kind)));
  if (d->create == nullptr || d->destroy == nullptr)
    return refuse("plug-in '" + name + "' has no create/destroy functions");
  PluginInfo info;
  info.kind = d->kind;
  info.name = name;
  info.version = d->version ? d->version : "";
  info.summary = d->summary ? d->summary : "";
  info.file = file;
  info.descriptor = d;
  try {
    info.schema = parseSchemaText(d->parameter_schema_json ? d->parameter_schema_json : "{}");
  } catch (const std::exception& e) {
    return refuse("plug-in '" + name + "': " + e.what());
  }
  for (const PluginInfo& other : plugins_) {
    if (other.name != name) continue;
    auto it = std::find_if(duplicates_.begin(), duplicates_.end(),
                           [&](const auto& dup) { return dup.first == name; });
    if (it == duplicates_.end()) {
      duplicates_.push_back({name, {other.file, file}});
    } else {
      it->second.push_back(file);
    }
    return refuse("duplicate plug-in name '" + name + "': already provided by " +
                  other.file.string());
  }
  loadedLibraries().push_back(std::move(lib));
  plugins_.push_back(std::move(info));
  return true;
}

const PluginInfo* PluginHost::find(PluginKind kind, const std::string& name) const {
  for (const PluginInfo& p : plugins_)
    if (p.kind == kind && p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> PluginHost::names(PluginKind kind) const {
  std::vector<std::string> out;
  for (const PluginInfo& p : plugins_)
    if (p.kind == kind) out.push_back(p.name);
  std::sort(out.begin(), out.end());
  return out;
}

const PluginInfo& PluginHost::require(PluginKind kind, const std::string& name,
                                      const std::string& where) const {
  for (const auto& [dup, files] : duplicates_) {
    if (dup != name) continue;
    std::vector<std::string> list;
    for (const fs::path& f : files) list.push_back(f.string());
    throw InputError("",
                     {{where, "plug-in name '" + name + "' is provided by more than one library: " +
                                  join(list, ", ") + "; remove all but one"}});
  }
  if (const PluginInfo* p = find(kind, name)) return *p;
  const std::vector<std::string> available = names(kind);
  std::string msg = "unknown " + std::string(kindName(kind)) + " plug-in '" + name + "'";
  const std::string near = closestMatch(name, available);
  if (!near.empty()) msg += "; did you mean '" + near + "'?";
  msg += available.empty() ? "; no " + std::string(kindName(kind)) + " plug-ins were found"
                           : "; available: " + join(available, ", ");
  for (const PluginInfo& p : plugins_)
    if (p.name == name) msg += " ('" + name + "' is a " + kindName(p.kind) + " plug-in)";
  throw InputError("", {{where, msg}});
}

void PluginHost::validateSection(PluginKind kind, Json& section, const std::string& path,
                                 Diagnostics& diag, const SchemaContext& ctx) const {
  if (!section.is_object()) {
    diag.add(path, "expected an object {\"plugin\": NAME, \"params\": {...}}");
    return;
  }
  for (const auto& [k, v] : section.items()) {
    (void)v;
    if (k != "plugin" && k != "params") {
      const std::string near = closestMatch(k, {"plugin", "params"});
      diag.add(path + "/" + k, near.empty() ? "unknown key; allowed keys: plugin, params"
                                            : "unknown key; did you mean '" + near + "'?");
    }
  }
  if (!section.contains("plugin") || !section["plugin"].is_string()) {
    const std::vector<std::string> available = names(kind);
    diag.add(path, "missing required key 'plugin' (a " + std::string(kindName(kind)) +
                       " plug-in name; available: " + join(available, ", ") + ")");
    return;
  }
  const std::string name = section["plugin"].get<std::string>();
  const PluginInfo* info = nullptr;
  try {
    info = &require(kind, name, path + "/plugin");
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.items()) diag.add(d.where, d.message);
    return;
  }
  if (!section.contains("params")) section["params"] = Json::object();
  if (!section["params"].is_object()) {
    diag.add(path + "/params", "expected object, got " + section["params"].dump());
    return;
  }
  validateSchema(info->schema, section["params"], path + "/params", diag, ctx);
}

void* PluginHost::create(PluginKind kind, const Json& section, const PluginInfo*& info) const {
  const std::string name = section.at("plugin").get<std::string>();
  info = &require(kind, name, "plugin");
  // A plug-in reads its parameters with their defaults filled in (plugin_support.h).
  Json given = section.contains("params") ? section["params"] : Json::object();
  fillSchemaDefaults(info->schema, given);
  const std::string params = given.dump();
  char error[2048] = {0};
  void* object = info->descriptor->create(params.c_str(), error, sizeof error);
  if (object == nullptr)
    throw InputError(
        "", {{std::string(kindName(kind)) + " plug-in '" + name + "' (" + info->file.string() + ")",
              std::string("could not be created: ") + (error[0] ? error : "no message")}});
  return object;
}

ContactHandle PluginHost::createContact(const Json& section) const {
  const PluginInfo* info = nullptr;
  void* p = create(PluginKind::Contact, section, info);
  return ContactHandle(info, static_cast<ContactModel*>(p));
}

WearHandle PluginHost::createWear(const Json& section) const {
  const PluginInfo* info = nullptr;
  void* p = create(PluginKind::Wear, section, info);
  return WearHandle(info, static_cast<WearModel*>(p));
}

ExcitationHandle PluginHost::createExcitation(const Json& section) const {
  const PluginInfo* info = nullptr;
  void* p = create(PluginKind::Excitation, section, info);
  return ExcitationHandle(info, static_cast<Excitation*>(p));
}

}  // namespace polywear
