// Study files and bad input (issue 12): one-line InputErrors naming the study file, the parameter
// and the problem; non-positive draws refused (not clipped); warnings for suspicious input.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cbm/error.hpp"
#include "cbm/mc/design.hpp"
#include "cbm/mc/run.hpp"
#include "cbm/mc/stage.hpp"
#include "cbm/mc/study.hpp"
#include "cbm/rotor/rotor_analysis.hpp"

namespace cbm::mc {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(CBM_SOURCE_DIR) / "tests" / "mc" / "data";

std::string study_text(const std::string& params, const std::string& head = "samples: 4\nseed: 1\n") {
  return "rotor: rotor.yaml\n" + head + "stages: [sections]\nparameters:\n" + params;
}
Study parse(const std::string& text) { return parse_study(text, "s.yaml", kData); }

// The message is one line and contains each of the given parts.
void expect_error(const std::function<void()>& f, std::initializer_list<const char*> parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    for (const char* p : parts) EXPECT_NE(m.find(p), std::string::npos) << "'" << p << "' not in: " << m;
  }
}

TEST(Study, ReadsTheShippedUh60aStudies) {
  for (const char* f : {"uh60a_mc_material.yaml", "uh60a_mc_fibre.yaml"}) {
    const Study s = read_study(fs::path(CBM_SOURCE_DIR) / "layups" / f);
    EXPECT_EQ(s.samples, 1000);
    EXPECT_EQ(s.sampling, Sampling::Lhs);
    // the reference chain of the study: sections -> fan plot -> hover -> forward flight
    EXPECT_EQ(s.stages, (std::vector<StageKind>{StageKind::Sections, StageKind::Fanplot, StageKind::Hover, StageKind::Flight}));
    EXPECT_TRUE(s.warnings.empty());
  }
  const Study m = read_study(fs::path(CBM_SOURCE_DIR) / "layups" / "uh60a_mc_material.yaml");
  ASSERT_EQ(m.parameters.size(), 8u);
  EXPECT_EQ(m.parameters[2].name, "ht_carbon");
  EXPECT_EQ(m.parameters[2].property, Property::G_12);
  EXPECT_EQ(*m.parameters[2].cov, 0.12);
  const Study f = read_study(fs::path(CBM_SOURCE_DIR) / "layups" / "uh60a_mc_fibre.yaml");
  ASSERT_EQ(f.parameters.size(), 4u);
  EXPECT_EQ(f.parameters[3].target, TargetKind::Layer);
  EXPECT_EQ(*f.parameters[3].sd, 5.0);
}

TEST(Study, ParseErrorsNameFileAndKey) {
  const std::string ok = "  - {material: ht_carbon, property: E_1, distribution: normal, cov: 0.07}\n";
  EXPECT_NO_THROW(parse(study_text(ok)));
  expect_error([&] { parse(study_text(ok, "samples: 0\nseed: 1\n")); }, {"s.yaml", "samples", "positive whole number"});
  expect_error([&] { parse(study_text(ok, "samples: 2.5\nseed: 1\n")); }, {"samples"});
  expect_error([&] { parse(study_text(ok, "samples: 3\n")); }, {"seed", "missing"});
  expect_error([&] { parse(study_text("  - {material: ht_carbon, property: E_1, distribution: normal, cov: -0.07}\n")); },
               {"s.yaml", "parameters[0] (ht_carbon E_1).cov", "must not be negative"});
  expect_error([&] { parse(study_text("  - {layer: box_45, property: orientation, distribution: normal, sd_deg: -1}\n")); },
               {"parameters[0] (box_45 orientation).sd_deg", "must not be negative"});
  expect_error([&] { parse(study_text("  - {material: ht_carbon, property: E_9, distribution: normal, cov: 0.1}\n")); },
               {"parameters[0].property", "unknown property 'E_9'"});
  expect_error([&] { parse(study_text("  - {material: ht_carbon, property: E_1, distribution: lognormal, cov: 0.1}\n")); },
               {"distribution", "unknown distribution 'lognormal'"});
  expect_error([&] { parse(study_text("  - {material: ht_carbon, property: E_1, distribution: normal}\n")); }, {"needs cov"});
  expect_error([&] { parse(study_text("  - {layer: box_45, property: E_1, distribution: normal, cov: 0.1}\n")); },
               {"material constant"});
  expect_error(
      [&] { parse(study_text("  - {material: ht_carbon, property: E_1, distribution: uniform, min: -1.0e9, max: 1.5e11}\n")); },
      {"E_1 must stay positive"});
  expect_error([&] { parse(study_text(ok + ok)); }, {"parameters[1]", "same property as parameters[0]"});
  expect_error([&] { parse("rotor: rotor.yaml\nsamples: 2\nseed: 1\nstages: [sections, wind]\nparameters:\n" + ok); },
               {"stages[1]", "unknown stage 'wind'"});
  expect_error([&] { parse("rotor: nowhere.yaml\nsamples: 2\nseed: 1\nparameters:\n" + ok); }, {"rotor", "cannot read"});
  expect_error([&] { parse("rotor: rotor.yaml\nsamples: 2\nseed: 1\nparameters: []\n"); }, {"parameters", "non-empty"});
  expect_error([&] { parse("rotor: [rotor.yaml\n"); }, {"s.yaml", "line"});
  const Study w = parse(study_text("  - {material: ht_carbon, property: E_1, distribution: normal, cov: 0.07, cv: 1}\n"));
  ASSERT_EQ(w.warnings.size(), 1u);
  EXPECT_NE(w.warnings[0].find("unknown key 'parameters[0].cv'"), std::string::npos);
}

// Issue 20: the study file goes through the one strict-YAML reader (duplicate keys, nearest-key
// suggestions, non-finite numbers: the messages of the rotor file), and the sizes of the scatter and
// of the study are checked before anything is drawn.
TEST(Study, StrictYamlAndRangeChecks) {
  const std::string ok = "  - {material: ht_carbon, property: E_1, distribution: normal, cov: 0.07}\n";
  expect_error([&] { parse("rotor: rotor.yaml\nsamples: 4\nsamples: 5\nseed: 1\nparameters:\n" + ok); },
               {"s.yaml", "line 3", "key 'samples' given twice", "first on line 2"});
  expect_error(
      [&] { parse(study_text("  - {material: ht_carbon, property: E_1, distribution: normal, cov: 0.07, cov: 0.1}\n")); },
      {"s.yaml", "key 'cov' given twice"});
  expect_error([&] { parse(study_text("  - {material: ht_carbon, property: E_1, distribution: normal, cov: .nan}\n")); },
               {"parameters[0] (ht_carbon E_1).cov", "not a finite number"});
  const Study near = parse("rotor: rotor.yaml\nsamples: 4\nseed: 1\nsampilng: lhs\nparameters:\n" + ok);
  ASSERT_EQ(near.warnings.size(), 1u);
  EXPECT_NE(near.warnings[0].find("unknown key 'sampilng' (line 4) (ignored; did you mean 'sampling'?)"), std::string::npos)
      << near.warnings[0];
  // The fibre-angle standard deviation: beyond 45 deg an error (sd_deg: 1e6 was accepted), beyond 10 deg
  // a warning; the same for `sd` and for the spread of a uniform min..max.
  expect_error([&] { parse(study_text("  - {layer: box_45, property: orientation, distribution: normal, sd_deg: 1e6}\n")); },
               {"parameters[0] (box_45 orientation).sd_deg", "beyond 45 deg"});
  expect_error([&] { parse(study_text("  - {layer: box_45, property: orientation, distribution: normal, sd: 50}\n")); },
               {"parameters[0] (box_45 orientation).sd", "beyond 45 deg"});
  expect_error(
      [&] { parse(study_text("  - {layer: box_45, property: orientation, distribution: uniform, min: -90, max: 180}\n")); },
      {"parameters[0] (box_45 orientation)", "min..max -90..180 deg", "beyond 45 deg"});
  EXPECT_TRUE(
      parse(study_text("  - {layer: box_45, property: orientation, distribution: normal, sd_deg: 10}\n")).warnings.empty());
  const Study wide = parse(study_text("  - {layer: box_45, property: orientation, distribution: normal, sd_deg: 20}\n"));
  ASSERT_EQ(wide.warnings.size(), 1u);
  EXPECT_NE(wide.warnings[0].find("parameters[0] (box_45 orientation).sd_deg: a standard deviation of 20 deg is large"),
            std::string::npos)
      << wide.warnings[0];
  // A relative standard deviation: above 100 % an error (a percentage given for a fraction), above 30 % a warning.
  expect_error([&] { parse(study_text("  - {material: ht_carbon, property: E_1, distribution: normal, cov: 7}\n")); },
               {"parameters[0] (ht_carbon E_1).cov", "above 100 %", "0.07 for 7 %"});
  const Study wcov = parse(study_text("  - {material: ht_carbon, property: E_1, distribution: normal, cov: 0.4}\n"));
  ASSERT_EQ(wcov.warnings.size(), 1u);
  EXPECT_NE(wcov.warnings[0].find("cov: 0.4 is a wide scatter"), std::string::npos) << wcov.warnings[0];
  // Samples: whole, positive and at most 1e6, refused before the design is allocated.
  expect_error([&] { parse(study_text(ok, "samples: 1e9\nseed: 1\n")); }, {"samples", "at most 1e+06", "1e9"});
  expect_error([&] { parse(study_text(ok, "samples: -3\nseed: 1\n")); }, {"samples", "positive whole number"});
  EXPECT_EQ(parse(study_text(ok, "samples: 1000000\nseed: 1\n")).samples, 1000000);
}

TEST(Study, BaselineChecksNameMaterialAndLayer) {
  expect_error(
      [&] { load_baseline(parse(study_text("  - {material: kevlar, property: E_1, distribution: normal, cov: 0.1}\n")), 1); },
      {"s.yaml", "parameters[0] (kevlar E_1)", "unknown material 'kevlar'", "ht_carbon"});
  expect_error(
      [&] {
        load_baseline(parse(study_text("  - {layer: box_30, property: orientation, distribution: normal, sd_deg: 2}\n")), 1);
      },
      {"parameters[0] (box_30 orientation)", "unknown layer 'box_30'"});
  expect_error(
      [&] { load_baseline(parse(study_text("  - {material: foam, property: E_1, distribution: normal, cov: 0.1}\n")), 1); },
      {"material 'foam' is isotropic", "no constant E_1"});
  const Baseline b = load_baseline(parse(study_text("  - {material: steel, property: E, distribution: normal, cov: 0.1}\n")), 1);
  ASSERT_EQ(b.warnings.size(), 1u);
  EXPECT_NE(b.warnings[0].find("used by no station"), std::string::npos);
}

// Decision: a draw that makes a constant non-positive is refused before any sample runs (design.hpp).
TEST(Study, NonPositiveDrawsAreRefusedNotClipped) {
  const Study ok = parse(
      study_text("  - {material: ht_carbon, property: G_12, distribution: normal, cov: 0.12}\n", "samples: 1000\nseed: 1\n"));
  const Baseline b = load_baseline(ok, 1);
  const Design d = make_design(ok, b);  // cov 12 %: every draw positive
  EXPECT_GT(d.values.minCoeff(), 0.0);
  const Study wide = parse(
      study_text("  - {material: ht_carbon, property: G_12, distribution: normal, cov: 0.5}\n", "samples: 1000\nseed: 1\n"));
  expect_error([&] { make_design(wide, b); },
               {"s.yaml", "parameters[0] (ht_carbon G_12)", "not positive", "refused rather than clipped"});
  const Study nu = parse(study_text("  - {material: ht_carbon, property: nu_12, distribution: uniform, min: 0.3, max: 3.0}\n",
                                    "samples: 50\nseed: 1\n"));
  expect_error([&] { make_design(nu, b); }, {"s.yaml", "sample", "ht_carbon"});
  const Study thick =
      parse(study_text("  - {layer: box_0, property: thickness, distribution: normal, cov: 0.6}\n", "samples: 1000\nseed: 1\n"));
  expect_error([&] { make_design(thick, b); }, {"box_0/thickness", "not positive"});
}

TEST(Study, AeroStagesNeedTheRotorsAeroBlocks) {
  // tests/mc/data/rotor.yaml has no aero block.
  const Study s = parse(
      "rotor: rotor.yaml\nsamples: 2\nseed: 1\nstages: [sections, hover]\nparameters:\n"
      "  - {material: ht_carbon, property: E_1, distribution: normal, cov: 0.07}\n");
  const Baseline b = load_baseline(s, 1);
  expect_error([&] { make_stages(s, b); }, {"s.yaml", "stages", "hover needs the rotor file's aero block"});
  const Study f = parse(
      "rotor: rotor.yaml\nsamples: 2\nseed: 1\nstages: [sections, flight]\nparameters:\n"
      "  - {material: ht_carbon, property: E_1, distribution: normal, cov: 0.07}\n");
  expect_error([&] { make_stages(f, load_baseline(f, 1)); }, {"s.yaml", "stages", "flight needs the rotor file's aero block"});
}

TEST(Study, PerStationDrawsHaveOneDimensionPerStation) {
  const Study s =
      parse(study_text("  - {material: ht_carbon, property: E_1, distribution: normal, cov: 0.07, per_station: true}\n"
                       "  - {layer: box_45, property: orientation, distribution: normal, sd_deg: 5}\n"));
  const Baseline b = load_baseline(s, 1);
  const Design d = make_design(s, b);
  ASSERT_EQ(d.dims.size(), 3u);
  EXPECT_EQ(d.dims[0].name, "r0.05/ht_carbon/E_1");
  EXPECT_EQ(d.dims[1].name, "r1.00/ht_carbon/E_1");
  EXPECT_EQ(d.dims[2].name, "box_45/orientation");
  EXPECT_EQ(d.dims[2].nominal, 45.0);
  const auto in = station_inputs(s, b, d, 0);
  const int ht = b.material_index("ht_carbon");
  EXPECT_NE(in[0].materials[ht].C(0, 0), in[1].materials[ht].C(0, 0));  // independent draws per station
  EXPECT_EQ(in[0].orientation_offset, in[1].orientation_offset);        // one draw at every station
}

TEST(Study, PerBladeDrawsMakeTheBladesOfASampleDiffer) {
  // FORMATS.md section 8: per_blade on a blade_property draws it for every blade (the rotor file's 4).
  const Study s =
      parse(study_text("  - {blade_property: mass_scale, distribution: normal, cov: 0.01, per_blade: true}\n"
                       "  - {blade_property: pitch_offset_deg, distribution: normal, sd: 0.1, per_blade: true}\n"
                       "  - {blade_property: stiffness_scale, distribution: uniform, min: 0.95, max: 1.05}\n"));
  const Baseline b = load_baseline(s, 1);
  ASSERT_EQ(b.rotor.blades, 4);
  const Design d = make_design(s, b);
  ASSERT_EQ(d.dims.size(), 9u);
  EXPECT_EQ(d.dims[0].name, "blade1/mass_scale");
  EXPECT_EQ(d.dims[3].name, "blade4/mass_scale");
  EXPECT_EQ(d.dims[4].name, "blade1/pitch_offset_deg");
  EXPECT_EQ(d.dims[8].name, "stiffness_scale");
  EXPECT_EQ(d.dims[0].nominal, 1.0);
  EXPECT_EQ(d.dims[4].nominal, 0.0);
  dyn::RotorModel r = b.rotor;
  apply_blade_properties(s, d, 0, r);
  ASSERT_EQ(r.differences.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const dyn::BladeDifference& bd = r.differences[static_cast<std::size_t>(k)];
    EXPECT_EQ(bd.blade, k + 1);
    EXPECT_EQ(bd.mass_scale, d.values(0, k));
    EXPECT_EQ(bd.pitch_offset_deg, d.values(0, 4 + k));
    EXPECT_EQ(bd.stiffness_scale, 1.0);  // drawn once for the rotor: the blade itself is scaled
  }
  EXPECT_NE(r.differences[0].mass_scale, r.differences[1].mass_scale);
  const double k0 = b.rotor.blade.stations[0].stiffness(3, 3);
  EXPECT_DOUBLE_EQ(r.blade.stations[0].stiffness(3, 3), d.values(0, 8) * k0);
  // The section draws do not see the blade properties.
  for (const StationInputs& in : station_inputs(s, b, d, 0)) EXPECT_FALSE(in.materials_changed || in.angles_changed);
  expect_error([] { (void)parse(study_text("  - {blade_property: mass_scal, distribution: normal, cov: 0.01}\n")); },
               {"parameters[0].blade_property", "unknown blade property 'mass_scal'"});
  expect_error([] { (void)parse(study_text("  - {blade_property: pitch_offset_deg, distribution: normal, cov: 0.01}\n")); },
               {"pitch_offset_deg", "no relative scatter"});
  expect_error(
      [] { (void)parse(study_text("  - {blade_property: mass_scale, property: rho, distribution: normal, cov: 0.01}\n")); },
      {"parameters[0].property", "names its property itself"});
}

TEST(Study, PerBladeMaterialDrawsGiveEveryBladeItsOwnSections) {
  // A material drawn per blade: one dimension per blade, each blade's stations see only its own.
  const Study s =
      parse(study_text("  - {material: ht_carbon, property: E_1, distribution: normal, cov: 0.07, per_blade: true}\n"
                       "  - {layer: box_45, property: orientation, distribution: normal, sd_deg: 5}\n"));
  EXPECT_TRUE(per_blade_sections(s));
  const Baseline b = load_baseline(s, 1);
  const Design d = make_design(s, b);
  ASSERT_EQ(d.dims.size(), 5u);
  EXPECT_EQ(d.dims[0].name, "blade1/ht_carbon/E_1");
  EXPECT_EQ(d.dims[3].name, "blade4/ht_carbon/E_1");
  EXPECT_EQ(d.dims[3].blade, 3);
  EXPECT_EQ(d.dims[4].blade, -1);
  const int ht = b.material_index("ht_carbon");
  const auto in1 = station_inputs(s, b, d, 0, 0), in2 = station_inputs(s, b, d, 0, 1);
  EXPECT_NE(in1[0].materials[ht].C(0, 0), in2[0].materials[ht].C(0, 0));  // independent draws per blade
  EXPECT_EQ(in1[0].orientation_offset, in2[0].orientation_offset);        // one draw for every blade
}

TEST(Study, CanonicalHashCoversTheStudyNotItsLocation) {
  const std::string p = "  - {material: ht_carbon, property: E_1, distribution: normal, cov: 0.07}\n";
  const Study a = parse(study_text(p)), b = parse("# a comment\n" + study_text(p));
  EXPECT_EQ(canonical_study_json(a), canonical_study_json(b));
  EXPECT_NE(canonical_study_json(a), canonical_study_json(parse(study_text(p, "samples: 4\nseed: 2\n"))));
  EXPECT_NE(
      canonical_study_json(a),
      canonical_study_json(parse(study_text("  - {material: ht_carbon, property: E_1, distribution: normal, cov: 0.08}\n"))));
}

}  // namespace
}  // namespace cbm::mc

namespace cbm::mc {
namespace {

// Regression (issue 20): the baseline of a study is the rotor `cbm modes` builds. It was rebuilt from
// the bare stations, which dropped the SONATA blade's swept reference axis, so a swept blade's study
// ran the straight blade (UH-60A swept 0.5 m aft over 0.9-1R: flap 3 5.310/rev against 4.175/rev).
// tests/chain/data/swept_blade.yaml sweeps 0.3 m aft and droops 0.1 m over its outer 0.95 m.
TEST(Baseline, IsTheRotorOfTheRotorLayerWithItsSweptAxis) {
  const fs::path dir = fs::path(testing::TempDir()) / "mc_swept";
  fs::create_directories(dir);
  fs::copy_file(fs::path(CBM_SOURCE_DIR) / "tests" / "chain" / "data" / "swept_blade.yaml", dir / "swept_blade.yaml",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "rotor.yaml") << "name: swept\nblades: 3\nradius: 4.959083\nhub_radius: 0.5\n"
                                       "blade: {sonata: swept_blade.yaml}\nspeed: {rpm: 300}\n"
                                       "fanplot: {from: 0.5, to: 1.0, steps: 2, modes: 4}\n";
  const Study s = parse_study(
      "rotor: rotor.yaml\nsamples: 2\nseed: 1\nstages: [sections, fanplot]\nparameters:\n"
      "  - {material: aluminium, property: E, distribution: normal, cov: 0.01}\n",
      (dir / "study.yaml").string(), dir);
  const Baseline b = load_baseline(s, 1);
  const RotorAnalysis ra = read_rotor(dir / "rotor.yaml", 1);
  ASSERT_FALSE(ra.rotor.blade.reference_axis.empty());
  ASSERT_EQ(b.rotor.blade.reference_axis.size(), ra.rotor.blade.reference_axis.size());
  for (std::size_t i = 0; i < ra.rotor.blade.reference_axis.size(); ++i)
    EXPECT_EQ(b.rotor.blade.reference_axis[i], ra.rotor.blade.reference_axis[i]) << i;
  const ModesAnalysis direct = analyse_modes(ra.rotor), study = analyse_modes(b.rotor);
  ASSERT_EQ(direct.modes.modes.size(), study.modes.modes.size());
  for (std::size_t i = 0; i < direct.modes.modes.size(); ++i)
    EXPECT_EQ(direct.modes.modes[i].frequency_hz, study.modes.modes[i].frequency_hz) << i;
}

}  // namespace
}  // namespace cbm::mc
