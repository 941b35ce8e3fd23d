#pragma once
// cbm/dyn/airframe.hpp - forced response of an airframe, given by its modes, to the rotor's hub loads
// (FORMATS.md section 12, `cbm vibration`). Method: NASA TM 102794 (Heffernan, Precetti & Johnson,
// "Vibration Analysis of the SA349/2 Helicopter", 1991), Eqs. 4-15 and appendix A: the rotor mass
// included in the modes at the hub is taken out (generalised mass M' = diag(m) - m_r Phi_t' Phi_t),
// the modes are re-diagonalised (K v = w^2 M' v, K = diag(m omega^2) unchanged), the damping is put on
// the new modes, and each harmonic of the hub loads is solved in the frequency domain.
//
// Offers:
//   read_airframe(path), parse_airframe(text, source)      -> AirframeModel   (airframe_model.cpp)
//   airframe_json(model)                                    -> the file's keys as JSON text
//   read_hub_loads(path, options), parse_*_hub_loads(...)   -> HubLoads        (airframe_loads.cpp)
//   airframe_without_rotor(model)                           -> AirframeModes   (appendix A)
//   with_mode_changes(model or modes, changes)              -> sensitivity studies (airframe_changes.cpp)
//   airframe_response(model, loads)                         -> VibrationResult (Eqs. 4-15)
//   vibration_json(result), write_vibration_json, write_vibration_svgs        (vibration.json, pictures)
//
// Frames: hub loads in the hub frame of FORMATS.md section 7; everything else in the airframe's own
// frame, the one its mode shapes are given in. Units: SI; accelerations in g = 9.80665 m/s^2.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cbm/core/constants.hpp"
#include "cbm/core/types.hpp"

namespace cbm::dyn {

/// A named point of the airframe (pilot seat, cabin floor, ...) and the modes' shapes there.
struct AirframePoint {
  std::string name;
  bool rotations = false;  // shapes have 6 components (x, y, z [m/m], rx, ry, rz [rad/m]), else 3
  Eigen::MatrixXd shapes;  // (3 or 6) x modes: per unit generalised coordinate, airframe frame
};

/// The airframe file of FORMATS.md section 12: modes in the airframe frame, the rotor mass at the hub
/// still in them.
struct AirframeModel {
  std::string name;
  std::string source;                                             // the file (or "airframe dict"): messages name it
  Eigen::Matrix3d hub_to_airframe = Eigen::Matrix3d::Identity();  // rotation of forces and moments [-]
  double rotor_mass_kg = 0.0;                                     // rotor mass included in the modes at the hub [kg]
  Eigen::VectorXd freq_hz;                              // natural frequency per mode, with the rotor mass [Hz]; 0: rigid body
  Eigen::VectorXd gen_mass_kg;                          // generalised mass per mode [kg]
  Eigen::VectorXd damping;                              // critical damping ratio per mode, of the airframe without the rotor [-]
  Eigen::Matrix<double, 6, Eigen::Dynamic> hub_shapes;  // 6 x modes: x, y, z [m/m], rx, ry, rz [rad/m]
  std::vector<AirframePoint> points;
  /// Number of modes (entries of freq_hz).
  int modes() const { return static_cast<int>(freq_hz.size()); }
};

/// Checks what is physical: at least one mode, frequencies >= 0, generalised masses > 0, damping in
/// [0, 1), shapes of the sizes the points say, a proper rotation, rotor mass >= 0 and below what the
/// modes hold at the hub (the reduced mass matrix positive definite). Throws cbm::InputError naming
/// model.source, the key and the problem. The readers call it; call it on a model built by hand.
void validate_airframe(const AirframeModel& model);

/// Reads and validates an airframe file (strict YAML as rotor files: unknown keys warn, duplicate keys
/// and non-finite numbers are errors). Warnings are appended to `warnings` when given.
AirframeModel read_airframe(const std::filesystem::path& file, std::vector<std::string>* warnings = nullptr);
/// The same from YAML (or JSON) text; `source` names it in messages.
AirframeModel parse_airframe(const std::string& text, const std::string& source, std::vector<std::string>* warnings = nullptr);

/// The model in the airframe file's keys as JSON (which is YAML: parse_airframe reads it back), for
/// edited copies (sensitivity studies) and the Python module's Airframe.to_dict().
std::string airframe_json(const AirframeModel& model, int indent = 1);

/// One harmonic of the hub loads: f(psi) = cos * cos(n psi) + sin * sin(n psi).
struct HubLoadHarmonic {
  int harmonic = 0;                 // n of n/rev, >= 1
  Vector6d cos = Vector6d::Zero();  // Fx, Fy, Fz [N], Mx, My, Mz [N m]; hub frame, about the hub centre
  Vector6d sin = Vector6d::Zero();
};

struct HubLoads {
  std::string source;                      // the file the loads came from
  std::string flight;                      // the CSV's flight counter of these rows (empty: none)
  double rpm = 0.0;                        // rotor speed [rev/min]
  std::vector<HubLoadHarmonic> harmonics;  // ascending, distinct
};

struct HubLoadsOptions {
  std::optional<double> rpm;   // [rev/min]: required for a CSV; a flight.json gives its own
  std::string flight;          // CSV with a `flight` column: the rows of this flight (required if several)
  std::vector<int> harmonics;  // keep only these; empty: every row of a CSV, the multiples of the blade
                               // count of a flight.json (all harmonics >= 1 when its blades differ)
};

/// A flight.json (FORMATS.md section 7) or a CSV of harmonics (section 12), told apart by the
/// extension (.json, .csv) or else by the first character. Errors name the file, the line or key.
HubLoads read_hub_loads(const std::filesystem::path& file, const HubLoadsOptions& options = {});
HubLoads parse_flight_hub_loads(const std::string& json_text, const std::string& source, const HubLoadsOptions& options = {});
HubLoads parse_csv_hub_loads(const std::string& text, const std::string& source, const HubLoadsOptions& options = {});

/// The airframe without the rotor (TM appendix A), in modes re-diagonalised against M'.
struct AirframeModes {
  Eigen::VectorXd freq_hz;     // natural frequency without the rotor mass [Hz]
  Eigen::VectorXd damping;     // critical damping ratio [-] (the file's value of file_mode)
  std::vector<int> file_mode;  // the file's mode (1-based) each new mode continues; ascending
  std::vector<bool> rigid;     // rigid-body mode (zero frequency)
  /// modes x modes: new mode j = sum_i coefficients(i, j) * file mode i, M'-orthonormal:
  /// coefficients' M' coefficients = I [kg], coefficients' K coefficients = diag(omega^2) [kg/s^2].
  Eigen::MatrixXd coefficients;
  Eigen::Matrix<double, 6, Eigen::Dynamic> hub_shapes;  // file hub shapes times coefficients
  std::vector<Eigen::MatrixXd> point_shapes;            // per point, likewise
  /// Mass the modes hold at the hub in their least massive direction, 1 / lambda_max(sum phi_t phi_t' / m)
  /// [kg]: the rotor mass must be smaller.
  double hub_apparent_mass_kg = 0.0;
};

/// Removes model.rotor_mass_kg (a point mass at the hub: translations only, as the TM) and
/// re-diagonalises. A zero rotor mass gives the file's modes exactly (mass-normalised).
AirframeModes airframe_without_rotor(const AirframeModel& model);

/// A change of one mode for a sensitivity study (NASA TM 102794 Table 8: frequencies and damping of
/// chosen modes). `mode` is the file's number (1-based).
struct ModeChange {
  int mode = 0;
  double freq_scale = 1.0;        // factor on the natural frequency [-], > 0
  std::optional<double> damping;  // new critical damping ratio [-], in [0, 1)
};

/// The file's modes changed (frequency with the rotor, damping), validated again; the rotor mass is
/// then removed from the changed modes. Errors name model.source and the change.
AirframeModel with_mode_changes(const AirframeModel& model, const std::vector<ModeChange>& changes);
/// The modes without the rotor changed instead (each by the file mode it continues): the shapes stay,
/// the frequency and damping of the airframe alone are what is changed.
AirframeModes with_mode_changes(const AirframeModes& modes, const std::vector<ModeChange>& changes, const std::string& source);

/// a cos(n psi) + b sin(n psi) = amplitude cos(n psi - phase).
struct Phasor {
  double cos = 0.0, sin = 0.0;
  /// hypot(cos, sin), in the units of the two parts.
  double amplitude() const;
  double phase_deg() const;  // atan2(sin, cos) [deg], in (-180, 180]
};

struct PointHarmonic {
  std::array<Phasor, 3> accel_g{};               // x, y, z acceleration [g], airframe frame
  std::array<Phasor, 3> angular_accel_rad_s2{};  // rx, ry, rz [rad/s^2] when the point has rotations
  std::vector<std::array<Phasor, 3>> modal_g;    // per AirframeModes mode: its part of accel_g [g]
};

struct PointResponse {
  std::string name;
  bool rotations = false;
  std::vector<PointHarmonic> harmonics;  // in VibrationResult::harmonics order
};

struct VibrationResult {
  std::string airframe;                // the model's name
  std::string hub_loads_source;        // the hub loads' file
  std::string flight;                  // its flight counter (a CSV of several flights), else empty
  double rpm = 0.0;                    // [rev/min]
  double rotor_mass_kg = 0.0;          // removed from the modes [kg]
  std::vector<int> harmonics;          // n of each solved harmonic
  Eigen::VectorXd freq_hz_with_rotor;  // per AirframeModes mode: the file's frequency of file_mode [Hz]
  AirframeModes modes;
  std::vector<PointResponse> points;
};

/// Steady forced response to each harmonic of `loads`: hub forces and moments rotated into the
/// airframe frame, generalised forces Psi_h' F, each mode as a damped oscillator at n Omega, point
/// accelerations summed over the modes. Throws cbm::NumericalError when an undamped mode sits exactly
/// at an excitation frequency.
VibrationResult airframe_response(const AirframeModel& model, const HubLoads& loads);
/// The same with the modes already re-diagonalised (for many load sets on one airframe).
VibrationResult airframe_response(const AirframeModel& model, const AirframeModes& modes, const HubLoads& loads);

/// vibration.json (FORMATS.md section 12) as text, and written to `file`.
std::string vibration_json(const VibrationResult& r, int indent = 1);
void write_vibration_json(const VibrationResult& r, const std::filesystem::path& file);
/// Pictures: vibration_accel.svg (acceleration harmonics per point, bars [g]) and
/// vibration_phasors_<point>.svg (modal contributions head to tail in the complex plane). Returns the
/// files written.
std::vector<std::filesystem::path> write_vibration_svgs(const VibrationResult& r, const std::filesystem::path& dir);

}  // namespace cbm::dyn
