#include "workflows/wear_evaluator.h"

#include <cmath>

#include "core/text.h"
#include "model/watchdog.h"

namespace polywear {

ContactState contactStateOf(const ContactInput& in, const ContactOutput& out) {
  ContactState c;
  c.normal_force_N = out.normal_force_N;
  c.creepage = in.creepage;
  c.semi_axis_a_m = out.semi_axis_a_m;
  c.semi_axis_b_m = out.semi_axis_b_m;
  c.c11 = out.c11;
  c.c22 = out.c22;
  c.c23 = out.c23;
  c.force_longitudinal_N = out.force_longitudinal_N;
  c.force_lateral_N = out.force_lateral_N;
  c.spin_moment_Nm = out.spin_moment_Nm;
  c.max_pressure_Pa = out.max_pressure_Pa;
  c.speed_m_s = in.speed_m_s;
  c.material = in.material;
  return c;
}

WearEvaluator::WearEvaluator(const PluginHost& host, const Json& wear_section,
                             const Json& contact_section)
    : wear_(host.createWear(wear_section)) {
  if (wear_->wantsPatch()) {
    contact_ = host.createContact(contact_section);
    elements_.resize(contact_->patchCapacity());
    if (elements_.empty()) contact_ = ContactHandle();
  }
}

WearOutput WearEvaluator::evaluate(const model::ContactRecord& rec) {
  WearOutput out;
  if (!rec.in_contact || rec.output.normal_force_N <= 0.0) return out;
  WearInput in;
  in.contact = contactStateOf(rec.input, rec.output);
  PatchBuffer patch;
  if (contact_) {
    patch.elements = elements_.data();
    patch.capacity = elements_.size();
    ContactOutput again;
    const watchdog::Scope watch(contact_.info(), "solve", NAN, rec.track_position_m);
    contact_.check(contact_->solve(rec.input, again, &patch), "solve");
    if (again.has_patch) in.patch = &patch;
  }
  {
    const watchdog::Scope watch(wear_.info(), "evaluate", NAN, rec.track_position_m);
    if (!wear_->evaluate(in, out))
      throw PluginError(wear_.info(),
                        "evaluate at track position " + formatNumber(rec.track_position_m) + " m",
                        wear_->lastError());
  }
  if (!std::isfinite(out.depth_m))
    throw PluginError(wear_.info(), "evaluate",
                      "returned a non-finite wear depth at track position " +
                          formatNumber(rec.track_position_m) + " m");
  return out;
}

}  // namespace polywear
