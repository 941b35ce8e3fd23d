#include "cbm/mc/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

#include "cbm/error.hpp"
#include "cbm/output_file.hpp"

namespace cbm::mc {

const OutputStats* Summary::find(const std::string& name) const {
  for (const auto& o : outputs)
    if (o.name == name) return &o;
  return nullptr;
}

double percentile(const std::vector<double>& v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = (static_cast<double>(v.size()) - 1.0) * q;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

Summary summarise(const std::vector<StoredSample>& rows) {
  Summary s;
  std::map<std::string, std::size_t> index;
  for (const StoredSample& r : rows) {
    if (!r.ok) {
      ++s.failed;
      s.failed_ids.push_back(r.id);
      continue;
    }
    ++s.samples;
    for (const auto& [name, v] : r.outputs) {
      auto [it, fresh] = index.try_emplace(name, s.outputs.size());
      if (fresh) {
        OutputStats o;
        o.name = name;
        s.outputs.push_back(std::move(o));
      }
      s.outputs[it->second].values.push_back(v);
    }
  }
  for (OutputStats& o : s.outputs) {
    o.n = static_cast<int>(o.values.size());
    double sum = 0.0;
    for (double v : o.values) sum += v;
    o.mean = sum / o.n;
    double ss = 0.0;
    for (double v : o.values) ss += (v - o.mean) * (v - o.mean);
    o.sd = o.n > 1 ? std::sqrt(ss / (o.n - 1)) : 0.0;
    o.cov = o.mean != 0.0 ? o.sd / std::abs(o.mean) : std::numeric_limits<double>::quiet_NaN();
    std::vector<double> sorted = o.values;
    std::sort(sorted.begin(), sorted.end());
    o.p05 = percentile(sorted, 0.05);
    o.p50 = percentile(sorted, 0.50);
    o.p95 = percentile(sorted, 0.95);
  }
  return s;
}

std::vector<double> running_sd(const std::vector<double>& x) {
  // Welford's update: one pass, the same values as the two-pass formula to round-off.
  std::vector<double> out;
  double mean = 0.0, m2 = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double d = x[k] - mean;
    mean += d / static_cast<double>(k + 1);
    m2 += d * (x[k] - mean);
    if (k >= 1) out.push_back(std::sqrt(m2 / static_cast<double>(k)));
  }
  return out;
}

std::string output_unit(const std::string& name) {
  const std::size_t slash = name.rfind('/');
  const std::string last = slash == std::string::npos ? name : name.substr(slash + 1);
  const auto ends = [&](const std::string& suffix) {
    return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  // 6x6 blocks in VABS order: 1-3 forces / translations, 4-6 moments / rotations.
  if (last.size() == 3 && (last[0] == 'K' || last[0] == 'M') && last[1] >= '1' && last[1] <= '6' && last[2] >= '1' &&
      last[2] <= '6') {
    const int rot = (last[1] >= '4') + (last[2] >= '4');
    if (last[0] == 'K') return rot == 0 ? "N" : rot == 1 ? "N m" : "N m^2";
    return rot == 0 ? "kg/m" : rot == 1 ? "kg" : "kg m";
  }
  if (name.find("per_rev") != std::string::npos || ends("/T") || ends("/Q") || last == "CT" || last == "CP" || last == "CQ" ||
      last == "figure_of_merit")
    return "-";
  if (name.find("frequency_hz") != std::string::npos) return "Hz";
  if (ends("_deg")) return "deg";
  if (ends("_m") || ends("_x2") || ends("_x3")) return "m";
  if (ends("_W")) return "W";
  if (ends("_N")) return "N";
  if (ends("_Nm")) return "N m";
  return "";
}

void write_summary_json(const Summary& s, const std::filesystem::path& file, const std::string& models_json) {
  using J = nlohmann::ordered_json;
  auto num = [](double v) { return std::isfinite(v) ? J(v) : J(nullptr); };
  J j;
  j["samples"] = s.samples;
  if (s.failed > 0) {
    j["failed"] = s.failed;
    j["failed_ids"] = s.failed_ids;
  }
  J outs = J::object();
  for (const OutputStats& o : s.outputs) {
    J e;
    e["mean"] = num(o.mean);
    e["sd"] = num(o.sd);
    e["cov"] = num(o.cov);
    e["p05"] = num(o.p05);
    e["p50"] = num(o.p50);
    e["p95"] = num(o.p95);
    if (o.n != s.samples) e["n"] = o.n;
    outs[o.name] = std::move(e);
  }
  J units = J::object();
  for (const OutputStats& o : s.outputs) units[o.name] = output_unit(o.name);
  j["outputs"] = std::move(outs);
  j["units"] = std::move(units);
  j["models"] = J::parse(models_json);
  write_text_file(file, j.dump(2) + '\n');
}

}  // namespace cbm::mc
