#pragma once
// cbm/rotor/input_checks.hpp - the checks of the values every entry point (the CLI, the Python module,
// libmc) passes besides the files: one place, one message each, so that `cbm flight --mu 1.5` and
// `Rotor.flight(mu=1.5)` are refused alike and before anything is allocated.
// Offers: check_jobs, check_rpm, check_flight_spec, check_hover_spec, check_aeroelastic_options,
//         check_modes_result.
#include <string>
#include <vector>

#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/dyn/flight_spec.hpp"
#include "cbm/dyn/modes.hpp"
#include "cbm/dyn/rotor_model.hpp"

namespace cbm::rotor {

/// Threads for sections or samples: 1..kMaxJobs; InputError naming `item` ("--jobs", "jobs").
inline constexpr int kMaxJobs = 256;
void check_jobs(int jobs, const std::string& item);

/// A count given by a caller (modes, beam elements, steps): lo..hi; InputError naming `item`.
void check_count(int value, int lo, int hi, const std::string& item);
inline constexpr int kMaxElements = 100000;  // beam elements along a blade (the CLI's --elements limit)

/// A rotor speed [rev/min]: finite and >= 0; InputError naming `item` ("--rpm", "rpm").
void check_rpm(double rpm, const std::string& item);

/// A flight condition: mu in [0, 1] (or a finite speed >= 0 [m/s]), a finite shaft angle within
/// +-90 deg, and the trim's targets (positive CT of a wind_tunnel or moments trim, positive weight of a
/// propulsive one, finite controls). InputError naming `source` (the rotor file) and the flight key.
void check_flight_spec(const dyn::FlightSpec& spec, const std::string& source);

/// Hover: finite collectives within +-90 deg, positive thrust coefficients.
void check_hover_spec(const dyn::HoverSpec& spec, const std::string& source);

/// The resource limits of the periodic solution: given harmonics at most kMaxHarmonics (the CLI's
/// --harmonics limit); the dense Jacobian of modes x (2H + 1) unknowns (H the given harmonics or the
/// default 2N + 2 of N blades) at most 2 GB; elements 1..kMaxElements. InputError naming `source`.
inline constexpr int kMaxHarmonics = 60;  // the blade response's harmonics; beyond: memory, not accuracy
void check_aeroelastic_options(const dyn::AeroelasticOptions& options, const dyn::RotorModel& rotor, const std::string& source);

/// The blade's elastic frequency scale against its rotor speed: the axial quarter-wave frequency
/// sqrt(EA / m) / (4 L) of every station over the nominal speed. Above 1e4/rev a warning (stiffness
/// or mass in other units than the rest?), above 1e7/rev an InputError: the centrifugal terms
/// (Omega^2) then sit below the rounding of the elastic ones and every rotating answer is noise.
void check_blade_scales(const dyn::RotorModel& rotor, const std::string& source, std::vector<std::string>& warnings);

/// Modes that cannot be right, solved at `rpm` [rev/min]: a non-finite frequency, or one <= 0 unless the blade is
/// articulated and not rotating (no rigid motion otherwise: clamped root, or a rotating articulated blade), is a
/// NumericalError naming `source`, the mode, the largest stiffness and the smallest mass (a stiffness scaled
/// wrongly, e.g. x1e42, leaves the eigenproblem without precision and every mode at 0 Hz).
void check_modes_result(const dyn::Modes& modes, const dyn::RotorModel& rotor, double rpm, const std::string& source);

}  // namespace cbm::rotor
