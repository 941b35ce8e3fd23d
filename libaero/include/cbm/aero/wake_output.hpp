#pragma once
// Outputs of the vortex wake (FORMATS.md section 7): wake.json and wake_geometry.svg.
// Offers: wake_json(geometry, indent) -> text, write_wake_svg(geometry, file, title).
//
// wake.json (hub frame, metres): {"blades": [{"points": [[x, y, z], ...], "age_deg": [...],
// "core_radius_m": [...], "continuation_from": index, "inboard": [{"points": ...}, ...], "lifting_line":
// [[x, y, z], ...]}], "core_radius_m": core at the blade, "free", "turns", "azimuth_step_deg", "mu",
// "contraction_r_over_R" (hover only), "tip_vortex_circulation_m2_s", "converged", "geometry_residual_R",
// "induced_residual", "iterations", "residual_history_R"}. A blade's "points" are its tip vortex from the
// blade on: the near wake's tip edge, the rolled-up tip vortex, then its straight continuation (from index
// "continuation_from"). The picture shows top and side views of the tip vortices at psi = 0.
#include <filesystem>
#include <string>

#include "cbm/aero/vortex_wake.hpp"

namespace cbm::aero {

/// The wake.json document of a geometry (indent < 0: one line).
std::string wake_json(const WakeGeometry& g, int indent = 1);

/// Top view (downstream at the bottom, advancing side on the right, as the disk plots) and side view (seen
/// from the retreating side, downstream to the right) of the tip vortices and inboard lines of every blade.
/// Throws cbm::InputError when the file cannot be written.
void write_wake_svg(const WakeGeometry& g, const std::filesystem::path& file, const std::string& title = "");

}  // namespace cbm::aero
