/** @file
Interface of a contact plug-in: normal and tangential wheel–rail contact. **/
#pragma once

#include "polywear/plugin.h"
#include "polywear/values.h"

namespace polywear {

/** A contact model. One object is used by one thread at a time; the host makes one
object per wheel and per parallel job. **/
class ContactModel : public PluginObject {
 public:
  /** Solves one contact. When `patch` is not null and the model has a patch solution
  (patchCapacity() > 0), fills it and sets out.has_patch = 1. **/
  virtual bool solve(const ContactInput& in, ContactOutput& out, PatchBuffer* patch) noexcept = 0;

  /** Number of patch elements solve() writes; 0 if the model has no patch solution. **/
  virtual std::size_t patchCapacity() const noexcept = 0;

 protected:
  ~ContactModel() = default;
};

}  // namespace polywear
