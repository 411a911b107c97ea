/** @file From a recorded contact state to the wear plug-in's instantaneous wear. **/
#pragma once

#include <vector>

#include "model/wheelset_system.h"
#include "plugins/plugin_host.h"

namespace polywear {

/** The contact state a wear model sees: the solved contact and the creepages, speed
and material it was solved for. **/
ContactState contactStateOf(const ContactInput& in, const ContactOutput& out);

/** One wear plug-in object and, when the model wants the patch fields and the contact
model has them, a contact object of its own to solve the patch again at recorded
steps (the force elements never fill patch buffers). Not shared between threads. **/
class WearEvaluator {
 public:
  WearEvaluator(const PluginHost& host, const Json& wear_section, const Json& contact_section);
  /** Wear of the strip passing the patch now; zero when the wheel is off the rail. **/
  WearOutput evaluate(const model::ContactRecord& rec);
  const PluginInfo& info() const { return wear_.info(); }

 private:
  WearHandle wear_;
  ContactHandle contact_;
  std::vector<PatchElement> elements_;
};

}  // namespace polywear
