// The stages of a sample: sections (the beam properties of each station), fanplot (rotating
// frequencies over the rotor file's sweep, as `cbm fanplot`), hover and flight (the aeroelastic
// response, as `cbm hover` / `cbm flight`).
#include <numbers>

#include <fmt/format.h>

#include "cbm/dyn/aeroelastic.hpp"
#include "cbm/dyn/fanplot.hpp"
#include "cbm/error.hpp"
#include "cbm/mc/stage.hpp"
#include "cbm/rotor/rotor_analysis.hpp"

namespace cbm::mc {
namespace {

/// The baseline's aerodynamics, which hover and flight need (InputError naming the study file).
const dyn::AeroelasticInputs& inputs(const Baseline& b, const std::string& study, const char* stage) {
  if (!b.aeroelastic) throw InputError(study, "stages", fmt::format("{} needs the rotor file's aero block", stage));
  return *b.aeroelastic;
}

class SectionsStage : public Stage {
 public:
  StageKind kind() const override { return StageKind::Sections; }
  void run(const SampleModel& m, Outputs& out) const override {
    for (std::size_t k = 0; k < m.sections.size(); ++k) {
      const SectionProperties& p = m.sections[k];
      const std::string& l = m.baseline.stations[k].label;
      for (int i = 0; i < 6; ++i)
        for (int j = i; j < 6; ++j) out.emplace_back(fmt::format("{}/K{}{}", l, i + 1, j + 1), p.timoshenko(i, j));
      for (int i = 0; i < 6; ++i)
        for (int j = i; j < 6; ++j) out.emplace_back(fmt::format("{}/M{}{}", l, i + 1, j + 1), p.mass(i, j));
      out.emplace_back(l + "/mass_center_x2", p.mass_center(0));
      out.emplace_back(l + "/mass_center_x3", p.mass_center(1));
      out.emplace_back(l + "/shear_center_x2", p.shear_center(0));
      out.emplace_back(l + "/shear_center_x3", p.shear_center(1));
      out.emplace_back(l + "/tension_center_x2", p.tension_center(0));
      out.emplace_back(l + "/tension_center_x3", p.tension_center(1));
    }
  }
};

// As `cbm fanplot` with its defaults: the rotor file's sweep and mode count, Coriolis included,
// modes about the nonlinear steady state, 40 beam elements. Each mode is named by its label at
// nominal speed (kind and order, as cbm modes); outputs per_rev and frequency_hz at the speed nearest
// to nominal, and frequency_hz at every speed of the sweep (for the fan plot with bands).
class FanplotStage : public Stage {
 public:
  explicit FanplotStage(const dyn::RotorModel& rotor) : speeds_rpm_(dyn::sweep_speeds_rpm(rotor)) {
    options_.modes = rotor.fanplot.modes;
    options_.problem = dyn::EigenProblem::Gyroscopic;
    options_.steady = dyn::SteadyModel::Nonlinear;
    options_.elements = 40;
  }
  StageKind kind() const override { return StageKind::Fanplot; }
  void run(const SampleModel& m, Outputs& out) const override {
    // Dissimilar blades (per-blade draws): the fan plot of blade 1, as the flight's series are.
    dyn::RotorModel first = m.rotor;
    if (!first.differences.empty()) first.blade = dyn::blade_of(first, 0), first.differences.clear();
    const dyn::FanPlot fp = rotor::analyse_fanplot(first, speeds_rpm_, options_).fanplot;
    std::size_t nom = 0;
    for (std::size_t k = 1; k < fp.speeds_rpm.size(); ++k)
      if (std::abs(fp.speeds_rpm[k] - fp.nominal_rpm) < std::abs(fp.speeds_rpm[nom] - fp.nominal_rpm)) nom = k;
    for (const auto& mode : fp.modes) {
      const std::string base = fmt::format("fanplot/{}{}", dyn::to_string(mode.kind), mode.order);
      out.emplace_back(base + "/per_rev@nominal", mode.per_rev[nom]);
      out.emplace_back(base + "/frequency_hz@nominal", mode.frequency_hz[nom]);
      for (std::size_t k = 0; k < fp.speeds_rpm.size(); ++k)
        out.emplace_back(fmt::format("{}/frequency_hz@{:g}rpm", base, fp.speeds_rpm[k]), mode.frequency_hz[k]);
    }
  }

 private:
  std::vector<double> speeds_rpm_;
  rotor::RotorModesOptions options_;
};

/// Hover at one thrust: the rotor file's first hover thrust target; else the weight of its
/// propulsive flight trim (or its trim thrust) at the rotor's speed and air; else the last collective
/// of its hover sweep. Outputs `hover/...`.
class HoverStage : public Stage {
 public:
  HoverStage(const Baseline& b, const std::string& study) : in_(inputs(b, study, "hover")), source_(b.rotor_file.string()) {
    const dyn::RotorModel& rotor = b.rotor;
    const double Omega = rotor.nominal_rpm * 2.0 * std::numbers::pi / 60.0, R = rotor.blade.radius;
    const double ts = in_.aero.air.density * std::numbers::pi * R * R * (Omega * R) * (Omega * R);
    if (b.hover && !b.hover->ct.empty())
      spec_.ct = {b.hover->ct.front()};
    else if (b.flight && b.flight->trim.type == dyn::TrimType::Propulsive)
      spec_.ct = {b.flight->trim.weight_N / ts};
    else if (b.flight && b.flight->trim.ct > 0)
      spec_.ct = {b.flight->trim.ct};
    else if (b.hover && !b.hover->collective_deg.empty())
      spec_.collective_deg = {b.hover->collective_deg.back()};
    else
      throw InputError(study, "stages", "hover needs a hover block or a flight trim with a thrust or weight");
  }
  StageKind kind() const override { return StageKind::Hover; }
  void run(const SampleModel& m, Outputs& out) const override {
    const dyn::HoverResult h = rotor::analyse_hover(m.rotor, in_, spec_, {}, source_);
    const dyn::HoverPoint& p = h.points.front();
    if (!p.converged) throw NumericalError("hover: the collective did not converge");
    out.emplace_back("hover/collective_deg", p.collective_deg);
    out.emplace_back("hover/theta75_deg", p.theta75_deg);
    out.emplace_back("hover/CT", p.perf.CT);
    out.emplace_back("hover/CP", p.perf.CP);
    out.emplace_back("hover/figure_of_merit", p.figure_of_merit);
    out.emplace_back("hover/power_W", p.perf.power_W);
    out.emplace_back("hover/coning_deg", p.coning_deg);
    out.emplace_back("hover/tip_flap_m", p.tip_flap_m);
    out.emplace_back("hover/tip_lag_m", p.tip_lag_m);
    out.emplace_back("hover/tip_torsion_deg", p.tip_torsion_deg);
    out.emplace_back("hover/tip_elastic_flap_m", p.tip_elastic_flap_m);
    out.emplace_back("hover/tip_elastic_lag_m", p.tip_elastic_lag_m);
    out.emplace_back("hover/tip_elastic_torsion_deg", p.tip_elastic_torsion_deg);
  }

 private:
  const dyn::AeroelasticInputs& in_;
  std::string source_;  // the rotor file, for messages
  dyn::HoverSpec spec_;
};

/// The rotor file's flight condition, trimmed. Outputs `flight/...`, the N/rev hub loads as
/// `flight/4P/Fz/T` (N = blades); with dissimilar blades (per-blade draws) also the 1/rev ones
/// (`flight/1P/Fx/T`, ...) and the track split `flight/track_split_m`. A trim that does not converge
/// fails the sample.
///
/// Every sample starts from the baseline's trimmed flight (dyn::FlightStart: controls and, with
/// unsteady airfoils, the delta-airloads increments and section states): a sample is a small
/// perturbation of it, and the delta-airloads iteration from the quasi-steady start is most of a
/// flight's time. The start is fixed before any sample runs, so a sample's result does not depend on
/// threads or ranks; it moves the answer by no more than the solvers' tolerances.
// The delta-airloads coupling to 1e-6 instead of cbm flight's 1e-5: at 1e-5 the 4/rev hub loads of one
// flight carry up to 0.2 % of convergence error (1e-6: 2e-4), against the 1-2 % scatter the study
// measures (docs/monte_carlo.md) [-].
constexpr double kStudyUnsteadyTolerance = 1e-6;

class FlightStage : public Stage {
 public:
  FlightStage(const Baseline& b, const std::string& study) : in_(inputs(b, study, "flight")), source_(b.rotor_file.string()) {
    if (!b.flight) throw InputError(study, "stages", "flight needs the rotor file's flight block");
    spec_ = *b.flight;
    options_.unsteady_tolerance = kStudyUnsteadyTolerance;
    const dyn::FlightResult base = rotor::analyse_flight(b.rotor, in_, spec_, options_, source_);
    if (base.converged) options_.start = base.start;  // else every sample starts afresh
  }
  StageKind kind() const override { return StageKind::Flight; }
  void run(const SampleModel& m, Outputs& out) const override {
    const dyn::FlightResult f = rotor::analyse_flight(m.rotor, in_, spec_, options_, source_);
    if (!f.converged) {
      // Say which part failed: the trim, or (trim met) the unsteady sections' increments.
      if (f.unsteady != aero::UnsteadyModel::QuasiSteady && f.unsteady_change > options_.unsteady_tolerance)
        throw NumericalError(
            fmt::format("flight: the unsteady airloads did not settle (increment change {:.3g} after {} "
                        "delta-airloads solutions; trim residual {:.3g})",
                        f.unsteady_change, f.unsteady_iterations, f.trim_residual));
      throw NumericalError(fmt::format("flight: trim did not converge (residual {:.3g})", f.trim_residual));
    }
    out.emplace_back("flight/theta0_deg", f.theta0_deg);
    out.emplace_back("flight/theta75_deg", f.theta75_deg);
    out.emplace_back("flight/theta1c_deg", f.theta1c_deg);
    out.emplace_back("flight/theta1s_deg", f.theta1s_deg);
    out.emplace_back("flight/shaft_deg", f.shaft_deg);
    out.emplace_back("flight/CT", f.perf.CT);
    out.emplace_back("flight/CP", f.perf.CP);
    out.emplace_back("flight/power_W", f.perf.power_W);
    out.emplace_back("flight/beta0_deg", f.beta0_deg);
    out.emplace_back("flight/beta1c_deg", f.beta1c_deg);
    out.emplace_back("flight/beta1s_deg", f.beta1s_deg);
    double mean = 0.0, lo = 1e300, hi = -1e300;
    for (double w : f.tip_flap_m) mean += w / f.tip_flap_m.size(), lo = std::min(lo, w), hi = std::max(hi, w);
    out.emplace_back("flight/tip_flap_mean_m", mean);
    out.emplace_back("flight/tip_flap_peak_to_peak_m", hi - lo);
    const std::string np = fmt::format("flight/{}P/", f.blades);
    static const char* names[6] = {"Fx/T", "Fy/T", "Fz/T", "Mx/Q", "My/Q", "Mz/Q"};
    for (int c = 0; c < 6; ++c) out.emplace_back(np + names[c], f.vibratory[static_cast<std::size_t>(c)]);
    if (!f.tracking_tip_flap_m.empty()) {
      // Dissimilar blades (per-blade draws): the 1/rev hub loads they create and the track split.
      const double T = std::abs(f.hub_fixed.c[2].cos.at(0)), Q = std::abs(f.hub_fixed.c[5].cos.at(0));
      for (std::size_t c = 0; c < 6; ++c)
        out.emplace_back(std::string("flight/1P/") + names[c], f.hub_fixed.c[c].amplitude(1) / (c < 3 ? T : Q));
      out.emplace_back("flight/track_split_m", dyn::track(f).split_m);
    }
  }

 private:
  const dyn::AeroelasticInputs& in_;
  std::string source_;  // the rotor file, for messages
  dyn::FlightSpec spec_;
  dyn::AeroelasticOptions options_;
};

}  // namespace

std::vector<std::string> section_output_names(const std::string& l) {
  std::vector<std::string> n;
  for (const char* mat : {"K", "M"})
    for (int i = 0; i < 6; ++i)
      for (int j = i; j < 6; ++j) n.push_back(fmt::format("{}/{}{}{}", l, mat, i + 1, j + 1));
  for (const char* c :
       {"mass_center_x2", "mass_center_x3", "shear_center_x2", "shear_center_x3", "tension_center_x2", "tension_center_x3"})
    n.push_back(l + "/" + c);
  return n;
}

std::vector<std::unique_ptr<Stage>> make_stages(const Study& study, const Baseline& baseline) {
  std::vector<std::unique_ptr<Stage>> out;
  for (StageKind k : study.stages) {
    switch (k) {
      case StageKind::Sections: out.push_back(std::make_unique<SectionsStage>()); break;
      case StageKind::Fanplot: out.push_back(std::make_unique<FanplotStage>(baseline.rotor)); break;
      case StageKind::Hover: out.push_back(std::make_unique<HoverStage>(baseline, study.source)); break;
      case StageKind::Flight: out.push_back(std::make_unique<FlightStage>(baseline, study.source)); break;
    }
  }
  return out;
}

}  // namespace cbm::mc
