// The threaded study driver and what the MPI driver shares with it.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cbm/core/threads.hpp"
#include "cbm/error.hpp"
#include "cbm/mc/plots.hpp"
#include "cbm/mc/sha256.hpp"
#include "run_detail.hpp"
#include "cbm/rotor/aero_outputs.hpp"

namespace cbm::mc {

std::string canonical_study_json(const Study& s) {
  using J = nlohmann::ordered_json;
  J j;
  j["rotor"] = s.rotor.filename().string();  // the contents are hashed separately, the location is not
  j["samples"] = s.samples;
  j["sampling"] = to_string(s.sampling);
  j["seed"] = s.seed;
  J st = J::array();
  for (StageKind k : s.stages) st.push_back(to_string(k));
  j["stages"] = st;
  J ps = J::array();
  for (const Parameter& p : s.parameters) {
    J e;
    e[p.target == TargetKind::Material ? "material" : p.target == TargetKind::Layer ? "layer" : "blade_property"] = p.name;
    e["property"] = to_string(p.property);
    if (p.per_blade) e["per_blade"] = true;
    e["distribution"] = to_string(p.distribution);
    if (p.cov) e["cov"] = *p.cov;
    if (p.sd) e["sd"] = *p.sd;
    if (p.min) e["min"] = *p.min;
    if (p.max) e["max"] = *p.max;
    e["per_station"] = p.per_station;
    ps.push_back(e);
  }
  j["parameters"] = ps;
  return j.dump();
}

std::string study_hash(const Study& s, const Baseline& b) { return sha256_hex(canonical_study_json(s) + '\0' + b.inputs_text); }

int launched_ranks() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE"})
    if (const char* e = std::getenv(v)) return std::max(1, std::atoi(e));
  return 0;
}

namespace detail {

Prepared prepare(const Study& study, const RunOptions& options, int jobs) {
  Prepared p;
  if (options.on_stage) options.on_stage("baseline: reading the rotor, meshing and solving its sections");
  p.baseline = load_baseline(study, jobs);
  if (options.log)
    for (const auto& w : p.baseline.warnings) *options.log << "cbm: warning: " << w << '\n';
  p.design = make_design(study, p.baseline);
  p.stages = make_stages(study, p.baseline);
  p.study_json = canonical_study_json(study);
  p.hash = study_hash(study, p.baseline);
  if (options.on_stage) options.on_stage("");
  return p;
}

Recorder::Recorder(SampleStore& store, const RunOptions& options, int existing, int total, std::size_t todo)
    : store_(store), options_(options), existing_(existing), total_(total), todo_(todo) {}

void Recorder::record(const StoredSample& s, const SampleResult* timing) {
  std::lock_guard<std::mutex> lock(m_);
  store_.insert(s);
  ++computed_;
  sum_wall_ += s.wall_s;
  if (timing) sum_sections_ += timing->sections_s, ++timed_;
  if (!options_.progress) return;
  const auto now = std::chrono::steady_clock::now();
  const auto interval = options_.progress_in_place ? std::chrono::duration<double>(0.25)
                                                   : std::chrono::duration<double>(options_.progress_interval_s);
  // Off a terminal the first line also waits an interval: a short run leaves stderr to its warnings.
  const auto since = printed_ || !options_.progress_in_place ? now - (printed_ ? last_ : t0_) : interval;
  if (since < interval && !(printed_ && computed_ == static_cast<int>(todo_))) return;
  last_ = now;
  const double el = std::chrono::duration<double>(now - t0_).count();
  const double rate = el > 0 ? computed_ / el : 0.0;
  const double left = rate > 0 ? (static_cast<double>(todo_) - computed_) / rate : 0.0;
  const int eta = static_cast<int>(std::lround(left));
  const std::string text = fmt::format("cbm mc: {}/{} samples, {:.2f} samples/s, ETA {}:{:02d}:{:02d}", existing_ + computed_,
                                       total_, rate, eta / 3600, eta / 60 % 60, eta % 60);
  if (options_.progress_in_place)
    std::cerr << '\r' << text << "   " << std::flush;
  else
    std::cerr << text << std::endl;
  printed_ = true;
}

void Recorder::end_progress() {
  if (printed_ && options_.progress_in_place) std::cerr << '\n';
  printed_ = false;
}

StoredSample to_stored(const SampleResult& r, const Design& design, const std::string& worker) {
  StoredSample s;
  s.id = r.id;
  s.ok = r.ok;
  s.inputs = sample_inputs(design, r.id);
  s.outputs = r.outputs;
  s.error = r.error;
  s.wall_s = r.wall_s;
  s.worker = worker;
  return s;
}

Summary finish(const Study& study, const Prepared& p, SampleStore& store, const RunOptions& options) {
  const std::vector<StoredSample> rows = store.rows();
  // Every stored row must be a sample of this design with its inputs (guards against a database
  // filled by another build that passed the hash check).
  for (const StoredSample& r : rows) {
    if (r.id < 0 || r.id >= p.design.samples())
      throw InputError(store.file().string(), fmt::format("sample {}", r.id), "id outside the study's samples");
    if (to_json_object(r.inputs) != to_json_object(sample_inputs(p.design, r.id)))
      throw InputError(store.file().string(), fmt::format("sample {}", r.id),
                       "stored inputs differ from the study's design (database of another study or build)");
  }
  Summary s = summarise(rows);
  write_summary_json(s, options.dir / "summary.json",
                     rotor::models_json(p.baseline.aeroelastic ? &*p.baseline.aeroelastic : nullptr, p.baseline.aero_defaults,
                                        p.baseline.rotor_file));
  if (options.pictures && s.samples > 0) write_pictures(s, p.baseline, study, options.dir);
  return s;
}

RunReport run_threads(const Study& study, const RunOptions& options) {
  RunReport rep;
  rep.jobs = std::max(1, options.jobs);
  Prepared p = prepare(study, options, rep.jobs);
  rep.baseline_s = p.baseline.seconds;
  rep.total = study.samples;
  SampleStore store(options.dir / "samples.sqlite", p.hash, p.study_json, options.resume);
  const std::vector<int> have = store.ids();
  rep.existing = static_cast<int>(have.size());
  std::vector<int> todo;
  {
    std::vector<char> done(study.samples, 0);
    for (int id : have)
      if (id >= 0 && id < study.samples) done[id] = 1;
    for (int i = 0; i < study.samples; ++i)
      if (!done[i]) todo.push_back(i);
  }
  Queue queue(todo, options.stop_after);
  Recorder rec(store, options, rep.existing, rep.total, queue.size());
  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<bool> stop{false};
  const int threads = std::min<int>(rep.jobs, std::max<int>(1, static_cast<int>(queue.size())));
  try {
    run_workers(threads, [&](int t) {
      try {
        Evaluator ev(study, p.baseline, p.design, p.stages);
        for (int id = queue.next(); id >= 0 && !stop; id = queue.next()) {
          const SampleResult r = ev.run(id);
          rec.record(to_stored(r, p.design, fmt::format("thread {}", t)), &r);
        }
      } catch (...) {
        stop = true;  // the other workers finish their sample and stop
        throw;
      }
    });
  } catch (...) {
    rec.end_progress();
    throw;
  }
  rec.end_progress();
  rep.run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.computed = rec.computed();
  rep.sample_s = rec.mean_sample_s();
  rep.sections_s = rec.mean_sections_s();
  rep.summary = finish(study, p, store, options);
  return rep;
}

}  // namespace detail

RunReport run_study(const Study& study, const RunOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(options.dir, ec);
  if (ec) throw InputError(options.dir.string(), "-o", "cannot create the directory: " + ec.message());
  const int ranks = launched_ranks();
  if (ranks > 1 && !built_with_mpi())
    throw InputError("", "mpirun",
                     fmt::format("this cbm was built without MPI, so {} ranks would each run the whole study into "
                                 "the same database: install OpenMPI (scripts/install-deps.sh) and rebuild, or use --jobs",
                                 ranks));
  if (ranks >= 1 && built_with_mpi()) return detail::run_mpi(study, options);
  return detail::run_threads(study, options);
}

}  // namespace cbm::mc
