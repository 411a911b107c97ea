/** @file
The wheelset-geometry section of a model or experiment file: its schema, its
cross-field checks and the builder of the contact geometry.

    "wheelset_geometry": {
      "wheel_profile": {"source": "s1002"},
      "rail_profile":  {"source": "file", "file": "profiles/MBench_UIC60_v3.prr",
                        "inclined_in_file": true},
      "gauge_m": 1.435, "flange_back_spacing_m": 1.360, "nominal_wheel_radius_m": 0.46,
      "rail_inclination": 0.025,
      "table": {"lateral_shift_max_m": 0.015, "lateral_shift_step_m": 1e-4,
                "roll_max_rad": 0.01, "roll_points": 11},
      "contact_point": {"method": "virtual_penetration", "table_normal_load_N": 122471.61,
                        "virtual_penetration_factor": 0.55,
                        "youngs_modulus_Pa": 2.1e11, "poisson_ratio": 0.28}
    }

Optional "right_wheel_profile" / "right_rail_profile" give the right side its own
profiles (same keys; y_P still points to that side's field side); without them the
right side uses the left's, mirrored. **/
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/errors.h"
#include "core/json_io.h"
#include "core/parameters.h"
#include "geometry/contact_geometry.h"
#include "geometry/profile.h"
#include "geometry/profile_io.h"
#include "geometry/wheelset_geometry.h"

namespace polywear::geometry {

/** One profile section: where the profile comes from and how its file is read. **/
struct ProfileSource {
  std::string source;  ///< "s1002" or "60e1" (generated), or "file"
  std::string file;    ///< with source "file"
  ProfileImportOptions import;
  double flange_back_to_taping_line_m{};  ///< wheels
  bool inclined_in_file{};                ///< rails
};

/** A section as declared: the set-up's numbers (its profiles not loaded yet), the rail
inclination and the profile sections. **/
struct WheelsetGeometrySection {
  WheelsetGeometrySetup setup;
  double rail_inclination{};
  ProfileSource wheel_profile, rail_profile;
  std::optional<ProfileSource> right_wheel_profile, right_rail_profile;
};

/** The declaration of the section (core/parameters.h): every key with its member,
default, range, unit and description; and that of one profile section. **/
const ParameterTable<WheelsetGeometrySection>& wheelsetGeometryParameters();
const ParameterTable<ProfileSource>& profileSourceParameters(ProfileKind kind);

/** Schema of the section (schema language of core/schema.h). A caller that builds the
table at a load of its own names it in `table_load` ("the model's static wheel load");
the section may then not set contact_point/table_normal_load_N, and one that does is
refused with that reason. **/
Json wheelsetGeometrySchema(const std::string& table_load = {});

/** Checks the schema cannot express, on a section that passed the schema: 'file'
given exactly when source is 'file', and every profile file readable. Diagnostics
carry the JSON path (and file:line for problems inside a profile file). **/
void checkWheelsetGeometry(const Json& section, const std::string& path, Diagnostics& diag);

/** Loads one profile section ({source, file, format, ...}); rails come back as laid
(inclined by `inclination` unless the source is a file marked inclined_in_file).
Throws InputError with the JSON path or the file and line. **/
Profile loadProfile(const Json& profile_section, ProfileKind kind, double inclination,
                    const std::string& path);

/** The set-up of a validated section; throws InputError (JSON path) when wrong. **/
WheelsetGeometrySetup makeWheelsetGeometrySetup(const Json& section, const std::string& path);

/** The set-up of a section that gives nothing: S1002 on 60E1 at 1:40 and every other
default of the declaration. The start of a set-up written in code. **/
WheelsetGeometrySetup defaultWheelsetGeometrySetup();

/** Builds the geometry (and its table) from a section. The section is validated again
(defaults filled, files resolved against the working folder when relative), so a
resolved section and a hand-written one both work; problems are InputErrors that name
the JSON path under `path`. With `table_normal_load_N` the table's contact points are
those of that load instead of the section's. **/
std::unique_ptr<WheelsetGeometry> buildWheelsetGeometry(
    const Json& section, const std::string& path = "/wheelset_geometry",
    std::optional<double> table_normal_load_N = std::nullopt);

/** The same, as the interface the dynamics uses. **/
std::unique_ptr<ContactGeometry> buildContactGeometry(
    const Json& resolved_section, const std::string& path = "/wheelset_geometry",
    std::optional<double> table_normal_load_N = std::nullopt);

}  // namespace polywear::geometry
