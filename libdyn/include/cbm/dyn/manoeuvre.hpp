#pragma once
// Manoeuvres (FORMATS.md section 7, `cbm manoeuvre`): from the trimmed `flight` condition, every
// blade and the inflow marched in time through prescribed histories of the body pitch rate, the
// load factor and the controls (linear between the given times). The hub motion enters the blade
// equations as rigid-body rates and accelerations of the rotating frame: the gyroscopic and
// centrifugal loads of the pitch rate, the Euler loads of its rate, and the hub's normal
// acceleration (n - 1) g (time_march.hpp, blade_aero.hpp HubMotion). Before t = 0 the march settles
// on the trim's periodic state (the time-marching check of the harmonic balance).
//
// Left out, and why: the fuselage's flight path does not respond (the histories are prescribed,
// as for the flight-test reconstructions of the UH-60A pull-up); the rates of the collective and
// cyclic inputs add no inertia of their own (control rates << Omega times the cyclic); the inflow
// model's flow parameters follow the instantaneous thrust but not the body rates.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "cbm/dyn/aeroelastic.hpp"

namespace cbm::dyn {

/// `manoeuvre`: histories at the times t_s; an empty history holds its trim value (rate 0, load factor 1).
struct ManoeuvreSpec {
  double duration_s = 0.0;                                   // [s]
  std::vector<double> t_s;                                   // [s], increasing, from 0
  std::vector<double> pitch_rate_deg_s;                      // body pitch rate about the hub y axis, nose up positive [deg/s]
  std::vector<double> load_factor;                           // normal acceleration of the hub over g [-]
  std::vector<double> theta0_deg, theta1c_deg, theta1s_deg;  // control histories [deg]
};

/// Bad histories (lengths, times not increasing, non-finite values, a duration outside the times'
/// reach): InputError naming `file` and the key.
void validate(const ManoeuvreSpec& spec, const std::string& file);

struct ManoeuvreOptions {
  int steps_per_rev = 360;  // azimuth steps per revolution of the march (1 deg)
  /// At most, to settle on the trim's periodic state before t = 0 (a rotor without lag damping never
  /// settles: the harmonic balance's state then starts the manoeuvre with a small free lag motion).
  int lead_in_revolutions = 3;
  double lead_in_tolerance = 1e-6;  // change of the harmonics between revolutions that ends the lead-in
  int output_every = 2;             // steps between outputs
  /// Blades <-> dynamic inflow iterations per step; 1: staggered, the inflow extrapolated from the
  /// last steps for the blades and then stepped with their forcing (time_march.hpp). Measured on the
  /// UH-60A pull-up (docs/aeroelastic.md): the staggered step moves the hub loads by 1e-4 of the
  /// thrust from the sweeps' converged answer, a fifth of what halving the 1 deg step moves them
  /// (8e-4), at half the cost of two sweeps.
  int inflow_sweeps = 1;
};

struct ManoeuvreSeries {
  double r = 0.0;                                                 // r/R [-]
  std::vector<double> flap_moment_Nm, lag_moment_Nm, torsion_Nm;  // blade 0, section frame (VABS M2, M3, M1)
};
struct AirloadSeries {
  double r = 0.0;                  // r/R of the lifting-line station nearest the one asked for [-]
  std::vector<double> m2cn, m2cm;  // blade 0 [-]
};

struct ManoeuvreResult {
  std::string rotor;
  int blades = 0;
  double rpm = 0.0;
  FlightResult trim;                 // the trimmed flight the manoeuvre starts from
  int lead_in_revolutions = 0;       // revolutions marched before t = 0
  double lead_in_change = 0.0;       // their last change (scaled; the lead-in settled when <= the tolerance)
  std::vector<double> t_s, psi_deg;  // per output [s], blade 0 azimuth [deg]
  std::vector<double> pitch_rate_deg_s, load_factor, theta0_deg, theta1c_deg, theta1s_deg;  // as applied
  std::array<std::vector<double>, 6> hub_loads;  // all blades on the hub, hub frame: Fx, Fy, Fz [N], Mx, My, Mz [N m]
  std::vector<double> tip_flap_m, tip_lag_m, tip_torsion_deg;  // blade 0 (lag positive aft)
  std::vector<ManoeuvreSeries> section_loads;                  // at r/R 0.1 .. 0.9
  std::vector<AirloadSeries> airloads;                         // near r/R 0.675, 0.865, 0.965 (the UH-60A's pressure stations)
  int steps = 0;                                               // march steps after t = 0
  double seconds = 0.0;
};

/// Trims `flight`, settles, and marches through `manoeuvre`. A trim that does not converge: InputError.
ManoeuvreResult analyse_manoeuvre(const RotorModel& rotor, const AeroelasticInputs& inputs, const FlightSpec& flight,
                                  const ManoeuvreSpec& manoeuvre, const AeroelasticOptions& options = {},
                                  const ManoeuvreOptions& march = {});

/// Hub motion and controls of a manoeuvre at time t [s] (linear between the given times, held after
/// the last one); `trim` gives the controls of an empty history [deg].
struct ManoeuvreInstant {
  double pitch_rate_deg_s = 0.0, pitch_accel_deg_s2 = 0.0, load_factor = 1.0;
  double theta0_deg = 0.0, theta1c_deg = 0.0, theta1s_deg = 0.0;
};
/// The instant at t [s] of a validated spec: pitch_accel is the slope of the pitch-rate history (0 outside the
/// given times), load factor 1 and the trim's controls where the spec gives no history, values held before 0.
ManoeuvreInstant manoeuvre_at(const ManoeuvreSpec& spec, double t, const FlightResult& trim);

/// The manoeuvre.json document as text (rotor, units, trim, lead-in, inputs, hub loads, section loads, airloads and
/// tip response against t_s), and written to `file` (InputError naming it when it cannot be written).
std::string manoeuvre_json(const ManoeuvreResult& m, int indent = 1);
void write_manoeuvre_json(const ManoeuvreResult& m, const std::filesystem::path& file);
/// Pictures: hub loads, tip response, section loads and airloads against time, with the inputs.
void write_manoeuvre_svgs(const ManoeuvreResult& m, const std::filesystem::path& dir);

}  // namespace cbm::dyn
