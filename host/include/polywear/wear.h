/** @file
Interface of a wear plug-in: from one contact state to the instantaneous wear depth of
the tread strip passing through the patch (METHOD §3 step 2). **/
#pragma once

#include "polywear/plugin.h"
#include "polywear/values.h"

namespace polywear {

struct WearInput {
  ContactState contact;
  /** Patch solution of the contact model, or null when it has none. **/
  const PatchBuffer* patch = nullptr;
};

class WearModel : public PluginObject {
 public:
  virtual bool evaluate(const WearInput& in, WearOutput& out) noexcept = 0;

  /** True when the model uses the local patch fields; the host then asks the
  contact model for them. A model that wants them must still work without them. **/
  virtual bool wantsPatch() const noexcept = 0;

 protected:
  ~WearModel() = default;
};

}  // namespace polywear
