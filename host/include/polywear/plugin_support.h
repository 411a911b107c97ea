/** @file
What a plug-in author writes against: adapters that turn an ordinary C++ class (which
may throw) into the noexcept interfaces of the ABI, and one macro per kind that writes
the descriptor and the exported entry point.

    class MyWear {
    public:
      explicit MyWear(const nlohmann::json& params);   // params: defaults filled in
      void evaluate(const polywear::WearInput& in, polywear::WearOutput& out);
      bool wantsPatch() const { return false; }
    };
    POLYWEAR_WEAR_PLUGIN(MyWear, "my_wear", "1.0.0", "One line summary", kSchemaJson)

The model class never sees Simbody or host types; exceptions it throws reach the user
as a message that names the plug-in. **/
#pragma once

#include <boost/dll/alias.hpp>
#include <nlohmann/json.hpp>

#include <cstring>
#include <exception>
#include <string>

#include "polywear/contact.h"
#include "polywear/excitation.h"
#include "polywear/plugin.h"
#include "polywear/wear.h"

namespace polywear::sdk {

inline void copyMessage(const char* message, char* buffer, std::size_t size) noexcept {
  if (buffer == nullptr || size == 0) return;
  std::strncpy(buffer, message, size - 1);
  buffer[size - 1] = '\0';
}

/** Runs f, turning any exception into `false` and a stored message. **/
template <class F>
bool guarded(std::string& error, F&& f) noexcept {
  try {
    f();
    return true;
  } catch (const std::exception& e) {
    try {
      error = e.what();
    } catch (...) {
    }
  } catch (...) {
    try {
      error = "unknown exception";
    } catch (...) {
    }
  }
  return false;
}

template <class Impl>
class ContactAdapter final : public ContactModel {
 public:
  explicit ContactAdapter(const nlohmann::json& params) : impl_(params) {}
  bool solve(const ContactInput& in, ContactOutput& out, PatchBuffer* patch) noexcept override {
    return guarded(error_, [&] { impl_.solve(in, out, patch); });
  }
  std::size_t patchCapacity() const noexcept override { return impl_.patchCapacity(); }
  const char* lastError() const noexcept override { return error_.c_str(); }

 private:
  Impl impl_;
  std::string error_;
};

template <class Impl>
class WearAdapter final : public WearModel {
 public:
  explicit WearAdapter(const nlohmann::json& params) : impl_(params) {}
  bool evaluate(const WearInput& in, WearOutput& out) noexcept override {
    return guarded(error_, [&] { impl_.evaluate(in, out); });
  }
  bool wantsPatch() const noexcept override { return impl_.wantsPatch(); }
  const char* lastError() const noexcept override { return error_.c_str(); }

 private:
  Impl impl_;
  std::string error_;
};

/** Defaults for excitation models: no wheel deviation, no rail displacement, nominal
support. A model overrides what it acts on and reports it in channels(). **/
class ExcitationBase {
 public:
  void prepare(const ExcitationSetup&) {}
  void sampleWheel(std::uint32_t, std::size_t n, double* deviation_m) {
    for (std::size_t i = 0; i < n; ++i) deviation_m[i] = 0.0;
  }
  void sampleRail(std::uint32_t, double, double, std::size_t n, double* vertical_m,
                  double* lateral_m) {
    for (std::size_t i = 0; i < n; ++i) vertical_m[i] = lateral_m[i] = 0.0;
  }
  void sampleSupport(double, double, std::size_t n, double* factor) {
    for (std::size_t i = 0; i < n; ++i) factor[i] = 1.0;
  }
};

template <class Impl>
class ExcitationAdapter final : public Excitation {
 public:
  explicit ExcitationAdapter(const nlohmann::json& params) : impl_(params) {}
  std::uint32_t channels() const noexcept override { return impl_.channels(); }
  bool prepare(const ExcitationSetup& setup) noexcept override {
    return guarded(error_, [&] { impl_.prepare(setup); });
  }
  bool sampleWheel(std::uint32_t side, std::size_t n, double* deviation_m) noexcept override {
    return guarded(error_, [&] { impl_.sampleWheel(side, n, deviation_m); });
  }
  bool sampleRail(std::uint32_t side, double x0_m, double dx_m, std::size_t n, double* vertical_m,
                  double* lateral_m) noexcept override {
    return guarded(error_, [&] { impl_.sampleRail(side, x0_m, dx_m, n, vertical_m, lateral_m); });
  }
  bool sampleSupport(double x0_m, double dx_m, std::size_t n, double* factor) noexcept override {
    return guarded(error_, [&] { impl_.sampleSupport(x0_m, dx_m, n, factor); });
  }
  const char* lastError() const noexcept override { return error_.c_str(); }

 private:
  Impl impl_;
  std::string error_;
};

/** create/destroy for the adapter A whose interface is I. **/
template <class A, class I>
void* createObject(const char* params_json, char* error, std::size_t error_size) noexcept {
  try {
    const nlohmann::json params = nlohmann::json::parse(params_json ? params_json : "{}");
    I* object = new A(params);
    return static_cast<void*>(object);
  } catch (const std::exception& e) {
    copyMessage(e.what(), error, error_size);
  } catch (...) {
    copyMessage("unknown exception", error, error_size);
  }
  return nullptr;
}

template <class A, class I>
void destroyObject(void* object) noexcept {
  delete static_cast<A*>(static_cast<I*>(object));
}

}  // namespace polywear::sdk

#define POLYWEAR_DETAIL_PLUGIN(KIND, ADAPTER, IFACE, NAME, VERSION, SUMMARY, SCHEMA) \
  namespace {                                                                        \
  const ::polywear::PluginDescriptor polywear_descriptor_ = {                        \
      ::polywear::kAbiVersion,                                                       \
      static_cast<std::uint32_t>(sizeof(::polywear::PluginDescriptor)),              \
      KIND,                                                                          \
      NAME,                                                                          \
      VERSION,                                                                       \
      SUMMARY,                                                                       \
      SCHEMA,                                                                        \
      &::polywear::sdk::createObject<ADAPTER, IFACE>,                                \
      &::polywear::sdk::destroyObject<ADAPTER, IFACE>};                              \
  const ::polywear::PluginDescriptor* polywear_entry_() noexcept {                   \
    return &polywear_descriptor_;                                                    \
  }                                                                                  \
  }                                                                                  \
  BOOST_DLL_ALIAS(polywear_entry_, polywear_plugin)

/** Declares a contact plug-in made of class IMPL (see ContactAdapter). **/
#define POLYWEAR_CONTACT_PLUGIN(IMPL, NAME, VERSION, SUMMARY, SCHEMA)                            \
  POLYWEAR_DETAIL_PLUGIN(::polywear::PluginKind::Contact, ::polywear::sdk::ContactAdapter<IMPL>, \
                         ::polywear::ContactModel, NAME, VERSION, SUMMARY, SCHEMA)

/** Declares a wear plug-in made of class IMPL (see WearAdapter). **/
#define POLYWEAR_WEAR_PLUGIN(IMPL, NAME, VERSION, SUMMARY, SCHEMA)                         \
  POLYWEAR_DETAIL_PLUGIN(::polywear::PluginKind::Wear, ::polywear::sdk::WearAdapter<IMPL>, \
                         ::polywear::WearModel, NAME, VERSION, SUMMARY, SCHEMA)

/** Declares an excitation plug-in made of class IMPL (see ExcitationAdapter). **/
#define POLYWEAR_EXCITATION_PLUGIN(IMPL, NAME, VERSION, SUMMARY, SCHEMA)                         \
  POLYWEAR_DETAIL_PLUGIN(::polywear::PluginKind::Excitation,                                     \
                         ::polywear::sdk::ExcitationAdapter<IMPL>, ::polywear::Excitation, NAME, \
                         VERSION, SUMMARY, SCHEMA)
