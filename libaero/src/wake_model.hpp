#pragma once
// The state of a vortex wake (cbm/aero/vortex_wake.hpp) shared by its steps: the topology (how many
// slices, ages, lines), the markers of every lifting line's wake at every time slice, the rolled-up
// loading at every shedding time, and the core radius by age. Internal to libaero.
//
// Indexing. Lifting line w (0 for identical blades, else the blade), time slice s (psi_s = s step; one
// slice when axisymmetric), wake age m (zeta_m = m step). Near wake: ages 0 .. near, one marker per panel
// edge e (age 0: the lifting line's edges at that time). Far wake: ages near .. ages, one marker per far
// line f (0 .. inboard - 1 the inboard sheet, inboard the tip vortex); age `near` of a far line is the
// centroid of its edges' near-wake markers. Continuation: points j = 1 .. ext_count at ages ages + j
// ext_factor. A marker of age m at slice s was shed at time index t = s - m (mod slices).
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "cbm/aero/vortex_wake.hpp"
#include "cbm/aero/wake_kernel.hpp"

namespace cbm::aero::wake {

// A line standing for a sheet of width w (the near-wake lattice's lines, the far wake's inboard lines)
// gets a core of at least kSheetCore w, so that it induces what the sheet would at distances beyond
// w / 2 instead of a line vortex's peak, and moves the wake as a sheet [-].
constexpr double kSheetCore = 0.5;

struct Topology {
  int blades = 1;    // N
  int lines = 1;     // lifting lines: 1 (identical blades) or N
  int stations = 0;  // panels n
  int edges = 1;     // n + 1
  int steps = 36;    // azimuth steps per revolution T
  int slices = 1;    // time slices P: T, or 1 when axisymmetric
  bool axisymmetric = false;
  double dpsi = 0.0;   // step [rad]
  int near = 3;        // near-wake ages J (the lattice spans ages 0 .. J)
  int ages = 144;      // last computed age M = turns T
  int inboard = 4;     // inboard far lines K
  int far_lines = 5;   // K + 1 (the last is the tip vortex)
  int ext_factor = 3;  // continuation step in azimuth steps
  int ext_max = 0;     // most continuation points per line

  int tip_line() const { return inboard; }
  int far_ages() const { return ages - near + 1; }
  /// Time index of a marker of age m at slice s.
  int shed_time(int s, int m) const {
    if (slices == 1) return 0;
    return ((s - m) % slices + slices) % slices;
  }
};

/// The markers of one lifting line's wake at one time slice (hub frame, on R).
struct Slice {
  std::vector<Vector3d> near;  // (near + 1) x edges, index m * edges + e
  std::vector<Vector3d> far;   // far_ages x far_lines, index (m - near) * far_lines + f
  std::vector<Vector3d> ext;   // ext_count x far_lines, index (j - 1) * far_lines + f
  int ext_count = 0;
  std::vector<Vector3d> stations;       // lifting-line points at this time [stations]
  std::vector<Vector3d> edge_velocity;  // induced velocity at the edges (age 0), free wake [edges]

  Vector3d& near_at(const Topology& t, int m, int e) { return near[static_cast<std::size_t>(m * t.edges + e)]; }
  const Vector3d& near_at(const Topology& t, int m, int e) const { return near[static_cast<std::size_t>(m * t.edges + e)]; }
  Vector3d& far_at(const Topology& t, int m, int f) { return far[static_cast<std::size_t>((m - t.near) * t.far_lines + f)]; }
  const Vector3d& far_at(const Topology& t, int m, int f) const {
    return far[static_cast<std::size_t>((m - t.near) * t.far_lines + f)];
  }
  const Vector3d& ext_at(const Topology& t, int j, int f) const {
    return ext[static_cast<std::size_t>((j - 1) * t.far_lines + f)];
  }
};

/// The loading of one lifting line at one shedding time and its roll-up into the far wake.
struct Loading {
  std::vector<double> gamma;    // panel circulation [stations]
  int peak = 0;                 // panel of the peak circulation (of the sign of the net circulation)
  std::vector<double> ring;     // far-wake rings between far lines f and f + 1 [far_lines - 1]
  std::vector<int> ring_panel;  // the panel whose circulation each ring carries (-1: none) [far_lines - 1]
  std::vector<double> line;     // far-line circulation [far_lines] (sum zero)
  std::vector<std::vector<std::pair<int, double>>> weights;  // per far line: (edge, weight), weights sum 1
  std::vector<double> sheet_core;  // per far line: core floor of a line standing for a sheet [R] (0: tip)
  double inboard_core = 0.0;       // core of the inboard sheet lumped into one line: half its span [R]
};

/// Everything of one wake.
struct Model {
  Topology topo;
  std::vector<double> edge_r;                 // edge radii r / R [edges]
  std::vector<std::vector<Slice>> slices;     // [line][slice]
  std::vector<std::vector<Loading>> loading;  // [line][time index]
  std::vector<double> core;                   // core radius [R] at half steps: core[2 m] at age m, [2 m + 1]
                                              // at age m + 1/2, for ages 0 .. ages + ext_max ext_factor
  Vector3d free_stream = Vector3d::Zero();    // (mu, 0, -lambda_free) [Omega R]
  double bound_core = 0.0;                    // core of the bound vortices [R]
  double near_convection_core = 0.0;          // least core of the near-wake lattice moving the wake [R]
  double lifting_line_core = 0.0;             // least core the lifting-line points see [R]
  double convection_overlap = 0.0;            // least core of a convection segment over its length [-]
  bool has_geometry = false;

  double core_at_half(int twice_age) const;
};

/// Where blade k's wake is at slice s: which line's slice, rotated by `rotation` about z [rad].
struct BladeSlice {
  int line = 0;
  int slice = 0;
  double rotation = 0.0;
};
BladeSlice blade_slice(const Topology& t, int blade, int s);

/// The slice k steps earlier than s, and the rotation that takes its points to where they are then: the
/// slice s - k, or for one axisymmetric slice the same slice turned back by k steps (the wake is steady in
/// the rotating frame).
inline int earlier_slice(const Topology& t, int s, int k) {
  return t.slices == 1 ? 0 : ((s - k) % t.slices + t.slices) % t.slices;
}
inline double earlier_rotation(const Topology& t, int k) { return t.slices == 1 ? -k * t.dpsi : 0.0; }

/// Rotation of p about z by angle a [rad].
inline Vector3d rotate_z(const Vector3d& p, double a) {
  if (a == 0.0) return p;
  const double c = std::cos(a), s = std::sin(a);
  return {c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z()};
}

// --- steps (one file each) ---

/// wake_loading.cpp: the roll-up of every shedding time's loading (gamma per time index: rows times,
/// columns stations) into far lines, rings, centroid weights and sheet cores.
void roll_up(const Topology& t, const std::vector<double>& edge_r, const Eigen::MatrixXd& gamma, std::vector<Loading>& out);
/// Mean |tip-vortex circulation| over the shedding times of every line [Omega R^2].
double mean_tip_strength(const Model& w);
/// The core radius table of the model (Model::core) from the growth law.
void fill_cores(Model& w, const CoreGrowth& growth);

/// wake_geometry.cpp: prescribed geometry of every marker (the lifting-line edges at age 0 must be set).
struct Prescription {
  PrescribedWake kind = PrescribedWake::Rigid;
  double ct = 0.0;         // thrust coefficient [-]
  double solidity = 0.0;   // N c / (pi R) [-]
  double twist_deg = 0.0;  // linear twist [deg]
  double lambda = 0.0;     // total inflow of the rigid helix: lambda_free + momentum lambda_i [-]
  double mu = 0.0;
};
void prescribe(Model& w, const Prescription& p);
/// Landgrebe's tip-vortex radius over its release radius and descent [R] at age zeta [rad].
struct LandgrebeConstants {
  double A = 0.78, Lambda = 0.0, k1 = 0.0, k2 = 0.0;
};
LandgrebeConstants landgrebe(double ct, double solidity, double twist_deg);
/// The far-wake markers at the junction age (centroids of their edges' near-wake markers).
void place_junction(Model& w);
/// The inboard lines of the free wake: from the junction on, carried by the free stream and the uniform
/// momentum inflow, (mu, 0, -lambda) per radian of age (Prescription::mu, lambda); in axial flight
/// contracting with the tip vortex.
void carry_sheets(Model& w, const Prescription& p);
/// The straight continuation of every far line beyond the computed ages, far_wake_radii from the hub:
/// each end point carried on with the velocity of its last revolution (prescribed wakes; in axial flight
/// without its radial part), or with `carried` (the free wake: a velocity of its own, not of its end, which
/// would feed back on the end's motion) [Omega R].
void extend(Model& w, const WakeSpec& spec, const Vector3d* carried = nullptr);

/// wake_segments.cpp: the vortex segments of the whole rotor at slice s.
/// A segment's circulation as a sum of panel circulations at shedding times: index (line * times + t) * n +
/// panel of the model's loading (times = loading rows per line), coefficient +-1.
struct StrengthTerm {
  int index = -1;
  double coef = 0.0;
};
using StrengthTerms = std::array<StrengthTerm, 2>;

struct SegmentSet {
  VortexSegments segments;
  std::vector<StrengthTerms> terms;               // per segment, filled when built for the influence map
  std::size_t bound_per_blade = 0;                // blade k's bound vortex is [k n, (k + 1) n)
  std::size_t recent_end = 0;                     // [0, recent_end): bound, near wake and far wake younger than one revolution
  std::vector<std::size_t> near_begin, near_end;  // blade k's near-wake lattice is [near_begin[k], near_end[k])
  std::size_t sheet_recent[2] = {0, 0};           // the inboard sheets of all blades younger than one revolution
  std::size_t sheet_old[2] = {0, 0};              // and older (continuation included)
};
/// What a segment set is for.
enum class SegmentUse {
  Loading,     // the current circulation (negligible segments left out): induced velocity at the lifting line
  Convection,  // the same with cores of at least convection_overlap of each segment's length (not the bound
               // vortices), the near-wake lattice's cores at least half its panels' width and half the
               // chord, and the inboard sheet lumped into one line at its centroid with a core of half its
               // span: the velocity that moves the tip vortices (thin lines a chord or less apart would wind
               // round one another within a step; a few sheet lines next to the tip vortex pair up with it)
  Influence,   // every segment whose circulation can be non-zero, of unit circulation, with its terms
};
void build_segments(const Model& w, int s, SegmentSet& out, SegmentUse use = SegmentUse::Loading);

/// Segment sets of every slice, built in parallel (the vectors keep their capacity between calls).
void all_segments(const Model& w, int jobs, std::vector<SegmentSet>& sets, SegmentUse use = SegmentUse::Loading);

/// wake_induced.cpp: induced velocity at points of a slice from its segment set.
enum class SegmentRange { All, Recent, Old };
struct Evaluation {
  int slice = 0;
  const Eigen::Matrix3Xd* points = nullptr;
  Eigen::Matrix3Xd* velocity = nullptr;  // the result is added; as many columns as points
  int exclude_bound = -1;                // leave this blade's bound vortex out (-1: none)
  int exclude_near = -1;                 // leave this blade's near-wake lattice out (-1: none)
  bool exclude_sheet = false;            // leave every blade's far inboard sheet out
  double min_core = 0.0;                 // least core the points see (lifting-line points) [R]
  int own_near = -1;                     // this blade's near-wake lattice is seen with its own cores (the
                                         // lifting line's own trailed vorticity: its spanwise resolution)
};
void evaluate(const std::vector<SegmentSet>& sets, const std::vector<Evaluation>& evaluations, SegmentRange range, int jobs);
/// The blade whose lifting line is line w (0 for identical blades).
inline int blade_of_line(const Topology& t, int line) { return t.lines > 1 ? line : 0; }
/// Induced velocity at the stations of every line and slice: [line][slice] 3 x stations [Omega R].
std::vector<std::vector<Eigen::Matrix3Xd>> station_velocities(const Model& w, const std::vector<SegmentSet>& sets, int jobs);

/// The linear map from the loading (columns: (line * times + t) * n + panel, times = loading rows per line)
/// to v_z at the stations of every line and slice (rows: (line * slices + s) * n + station), for the
/// geometry and roll-up of the model [Omega R per Omega R^2], into D (its storage reused when it has the
/// size: the map is tens of MB, and fresh pages for every refresh cost more than the sums in a VM).
void station_influence(const Model& w, int jobs, Eigen::MatrixXd& D);

/// wake_relaxation.cpp: relaxes the free wake in the field of the current loading.
struct Relaxation {
  std::vector<double> history;  // RMS change per iteration of the markers within settle_radius [R]
  double rms = 0.0, max = 0.0;  // of the last iteration, markers within settle_radius [R]
  double rms_all = 0.0;         // of the last iteration, every marker [R]
  int iterations = 0;
  bool converged = false;
};
Relaxation relax(Model& w, const WakeSpec& spec, const Prescription& sheets, int jobs);

}  // namespace cbm::aero::wake
