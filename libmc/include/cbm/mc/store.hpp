#pragma once
// DIR/samples.sqlite: one committed row per finished sample (SQLite, WAL journal).
//
//   meta(key TEXT PRIMARY KEY, value TEXT)   format = cbm-mc-samples, format_version = 1,
//                                            study_hash (SHA-256 of the canonical study and the
//                                            baseline files), study (canonical JSON), cbm_version
//   samples(id INTEGER PRIMARY KEY, inputs TEXT (JSON {name: value}), outputs TEXT (JSON
//           {name: value}, NULL when failed), status TEXT ('ok' | 'failed'), error TEXT,
//           wall_s REAL, worker TEXT)
//
// Doubles are written as JSON numbers in the shortest form that reads back to the same double, so
// statistics from the database are those of the computed values, bit for bit.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cbm/mc/stage.hpp"

namespace cbm::mc {

struct StoredSample {
  int id = 0;
  bool ok = false;
  Outputs inputs, outputs;
  std::string error;
  double wall_s = 0.0;
  std::string worker;  // "rank 0 thread 1": who computed it (information only)
};

class SampleStore {
 public:
  /// Opens DIR/samples.sqlite. A new file is created with the meta rows. An existing file is used
  /// only with `resume` and only if it is a cbm sample database of the same study_hash; otherwise
  /// cbm::InputError (foreign or corrupted file, a study that changed, an existing run without
  /// --resume).
  SampleStore(const std::filesystem::path& file, const std::string& study_hash, const std::string& study_json, bool resume);
  ~SampleStore();
  SampleStore(const SampleStore&) = delete;
  SampleStore& operator=(const SampleStore&) = delete;

  /// Ids of the rows already there, ascending.
  std::vector<int> ids() const;
  /// One transaction; cbm::InputError (naming the file) if SQLite cannot write.
  void insert(const StoredSample& s);
  /// All rows in id order.
  std::vector<StoredSample> rows() const;
  const std::filesystem::path& file() const;

 private:
  struct Impl;
  /// Sets up a new file in one transaction (WAL journal): the meta and samples tables and the meta rows
  /// (format, format_version, study_hash, study, cbm_version). cbm::InputError naming the file on failure.
  static void create(Impl& s, const std::string& hash, const std::string& study_json);
  std::unique_ptr<Impl> impl_;
};

/// JSON object text of (name, value) pairs in order; non-finite values become null.
std::string to_json_object(const Outputs& v);
/// Inverse of to_json_object (nulls are left out).
Outputs from_json_object(const std::string& text);

}  // namespace cbm::mc
