/** @file
The plug-in input of one contact case: material, speed, normal load, shape (curvatures,
semi-axes, or profiles at a lateral shift) and creepages, from a validated case with the
keys of `polywear contact` (workflows/contact_case.h). Shared by that command and by the
experiments that solve single contacts (compare_contact). **/
#pragma once

#include "core/json_io.h"
#include "geometry/contact_geometry.h"
#include "polywear/values.h"

namespace polywear {

/** The schema properties `curvatures_1_per_m` and `semi_axes_m` of a case that gives the
shape of the contact directly (each x-optional; the caller sets their descriptions). **/
Json contactShapeSchemas();

/** The plug-in input of a validated case; with profiles, `found` (if not null) receives
the contact point the geometry found. **/
ContactInput contactInputOf(const Json& contact_case, geometry::WheelRailContact* found = nullptr);

}  // namespace polywear
