// Whole studies in-process (issue 12): the same statistics whatever the thread count, and a run
// interrupted after some samples and resumed ends with the summary of an uninterrupted run, bit for
// bit. (The SIGKILL and MPI versions run the `cbm` executable: test_resume_kill.sh, test_mpi.sh.)
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "cbm/core/threads.hpp"
#include "cbm/error.hpp"
#include "cbm/mc/design.hpp"
#include "cbm/mc/evaluate.hpp"
#include "cbm/mc/run.hpp"
#include "cbm/mc/stage.hpp"

namespace cbm::mc {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(CBM_SOURCE_DIR) / "tests" / "mc" / "data";

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cbm_mc_run_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

RunReport run(const Study& s, const fs::path& dir, int jobs, bool resume = false, int stop_after = -1) {
  RunOptions o;
  o.dir = dir;
  o.jobs = jobs;
  o.resume = resume;
  o.stop_after = stop_after;
  o.pictures = false;
  return run_study(s, o);
}

TEST(Run, ThreadsInterruptionAndResumeGiveTheSameSummary) {
  use_single_threaded_blas();
  const Study s = read_study(kData / "study.yaml");
  const fs::path one = fresh_dir("one"), two = fresh_dir("two"), part = fresh_dir("part");
  const RunReport r1 = run(s, one, 1);
  EXPECT_EQ(r1.computed, 12);
  EXPECT_EQ(r1.summary.samples, 12);
  EXPECT_EQ(r1.summary.failed, 0);
  run(s, two, 2);
  const std::string ref = slurp(one / "summary.json");
  EXPECT_EQ(slurp(two / "summary.json"), ref);

  const RunReport a = run(s, part, 2, false, 5);  // "interrupted" after 5 samples
  EXPECT_EQ(a.computed, 5);
  EXPECT_THROW(run(s, part, 2), InputError);  // an existing database needs --resume
  const RunReport b = run(s, part, 1, true);
  EXPECT_EQ(b.existing, 5);
  EXPECT_EQ(b.computed, 7);
  EXPECT_EQ(slurp(part / "summary.json"), ref);
  const RunReport c = run(s, part, 2, true);  // nothing left: same summary again
  EXPECT_EQ(c.computed, 0);
  EXPECT_EQ(slurp(part / "summary.json"), ref);

  // Outputs the issue names, with plausible statistics.
  const Summary& sum = r1.summary;
  for (const char* n :
       {"r0.05/K11", "r1.00/K66", "r0.05/M11", "r0.05/mass_center_x2", "r0.05/shear_center_x2", "fanplot/flap1/per_rev@nominal"})
    EXPECT_NE(sum.find(n), nullptr) << n;
  const OutputStats* ea = sum.find("r0.05/K11");
  ASSERT_NE(ea, nullptr);
  EXPECT_GT(ea->cov, 0.0);
  EXPECT_LE(ea->p05, ea->p50);
  EXPECT_LE(ea->p50, ea->p95);
  // The rho draw is uniform with cov 5 %; the sections' mass follows it partly (other materials fixed).
  const OutputStats* m = sum.find("r0.05/M11");
  EXPECT_GT(m->cov, 0.0);
  EXPECT_LT(m->cov, 0.05);

  // A changed study is refused, not mixed in.
  Study changed = s;
  changed.seed = 8;
  EXPECT_THROW(run(changed, part, 1, true), InputError);
  for (const auto& d : {one, two, part}) fs::remove_all(d);
}

// A sample whose computation fails numerically becomes a failed row with the message; the
// statistics use the other samples and count the failure.
TEST(Run, NumericalFailuresAreRecordedAndCounted) {
  struct Failing : Stage {
    StageKind kind() const override { return StageKind::Fanplot; }
    void run(const SampleModel& m, Outputs& out) const override {
      const double ea = m.sections[0].timoshenko(0, 0);
      if (ea > m.baseline.stations[0].props.timoshenko(0, 0)) throw NumericalError("steady state did not converge (test)");
      out.emplace_back("ea", ea);
    }
  };
  const Study s = read_study(kData / "study.yaml");
  const Baseline b = load_baseline(s, 1);
  const Design d = make_design(s, b);
  std::vector<std::unique_ptr<Stage>> stages;
  stages.push_back(std::make_unique<Failing>());
  Evaluator ev(s, b, d, stages);
  std::vector<StoredSample> rows;
  int failed = 0;
  for (int id = 0; id < s.samples; ++id) {
    const SampleResult r = ev.run(id);
    if (!r.ok) {
      ++failed;
      EXPECT_EQ(r.error, "steady state did not converge (test)");
      EXPECT_TRUE(r.outputs.empty());
    }
    StoredSample x;
    x.id = id, x.ok = r.ok, x.outputs = r.outputs, x.error = r.error;
    rows.push_back(x);
  }
  ASSERT_GT(failed, 0);
  ASSERT_LT(failed, s.samples);
  const Summary sum = summarise(rows);
  EXPECT_EQ(sum.failed, failed);
  EXPECT_EQ(sum.samples, s.samples - failed);
  EXPECT_EQ(sum.find("ea")->n, s.samples - failed);
  EXPECT_LE(sum.find("ea")->p95, b.stations[0].props.timoshenko(0, 0));
}

TEST(Run, HoverAndFlightStages) {
  // The aeroelastic stages on a small rotor: their outputs are in the summary, and one thread and two
  // give the same statistics.
  use_single_threaded_blas();
  Study s = parse_study(
      "rotor: rotor_aero.yaml\nsamples: 3\nsampling: lhs\nseed: 3\nstages: [sections, hover, flight]\n"
      "parameters:\n  - {material: ht_carbon, property: E_1, distribution: normal, cov: 0.07}\n",
      (kData / "aero_study.yaml").string(), kData.string());
  const fs::path one = fresh_dir("aero1"), two = fresh_dir("aero2");
  const RunReport r = run(s, one, 1);
  EXPECT_EQ(r.summary.failed, 0);
  for (const char* n : {"hover/figure_of_merit", "hover/tip_flap_m", "flight/theta0_deg", "flight/4P/Fz/T", "flight/beta0_deg"})
    EXPECT_NE(r.summary.find(n), nullptr) << n;
  const OutputStats* ct = r.summary.find("flight/CT");
  ASSERT_NE(ct, nullptr);
  EXPECT_NEAR(ct->mean, 0.006, 1e-8);  // trimmed to its target in every sample
  run(s, two, 2);
  EXPECT_EQ(slurp(two / "summary.json"), slurp(one / "summary.json"));
}

TEST(Run, PerBladeDrawsRunTheDissimilarRotor) {
  // Blades of a sample differ (per_blade): the flight solves every blade, the hub loads get a 1/rev
  // in-plane force (mass imbalance) and the track a split, which identical blades do not have.
  use_single_threaded_blas();
  Study s = parse_study(
      "rotor: rotor_aero.yaml\nsamples: 3\nsampling: lhs\nseed: 3\nstages: [sections, fanplot, flight]\n"
      "parameters:\n  - {blade_property: mass_scale, distribution: normal, cov: 0.02, per_blade: true}\n"
      "  - {blade_property: pitch_offset_deg, distribution: normal, sd: 0.2, per_blade: true}\n",
      (kData / "blade_study.yaml").string(), kData.string());
  const fs::path dir = fresh_dir("per_blade");
  const RunReport r = run(s, dir, 2);
  EXPECT_EQ(r.summary.failed, 0);
  for (const char* n : {"flight/1P/Fx/T", "flight/track_split_m", "fanplot/flap1/per_rev@nominal"}) {
    const OutputStats* o = r.summary.find(n);
    ASSERT_NE(o, nullptr) << n;
    if (std::string(n) != "fanplot/flap1/per_rev@nominal") {
      EXPECT_GT(o->mean, 0.0) << n;
    }
  }
  const OutputStats* ct = r.summary.find("flight/CT");
  ASSERT_NE(ct, nullptr);
  EXPECT_NEAR(ct->mean, 0.006, 1e-8);  // still trimmed to its target
}

TEST(Run, PerBladeMaterialDrawsAnalyseEveryBladesSections) {
  // A material drawn per blade: each blade's sections are analysed with its own draw, so the blades
  // differ in mass and the flight sees a dissimilar rotor.
  use_single_threaded_blas();
  Study s = parse_study(
      "rotor: rotor_aero.yaml\nsamples: 2\nsampling: lhs\nseed: 5\nstages: [sections, flight]\n"
      "parameters:\n  - {material: im_carbon, property: rho, distribution: normal, cov: 0.05, per_blade: true}\n",
      (kData / "blade_material_study.yaml").string(), kData.string());
  const Baseline b = load_baseline(s, 1);
  const Design d = make_design(s, b);
  const auto stages = make_stages(s, b);
  Evaluator ev(s, b, d, stages);
  const std::vector<SectionProperties> p1 = ev.sections(0, nullptr, 0), p2 = ev.sections(0, nullptr, 1);
  EXPECT_NE(p1[0].mass(0, 0), p2[0].mass(0, 0));
  const SampleResult r = ev.run(0);
  ASSERT_TRUE(r.ok) << r.error;
  double split = -1.0;
  for (const auto& [name, v] : r.outputs)
    if (name == "flight/track_split_m") split = v;
  EXPECT_GT(split, 0.0);  // the blades fly out of track
}

}  // namespace
}  // namespace cbm::mc
