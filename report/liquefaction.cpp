#include "report/liquefaction.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "report/table.hpp"

namespace geo::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Index of the first cyclic stage of an element-test input (-1: none).
int first_cyclic_stage(const Json& input) {
  if (!input.contains("loading") || !input["loading"].is_array()) return -1;
  const Json& l = input["loading"];
  for (std::size_t k = 0; k < l.size(); ++k)
    for (const char* key : {"q", "tau"})
      if (l[k].contains(key) && l[k][key].is_array()) return static_cast<int>(k);
  return -1;
}

}  // namespace

LiquefactionResult analyse_liquefaction(const StudySpec& s, const ReportSpec& spec,
                                        const std::map<std::string, RunOutcome>& outcomes) {
  namespace fs = std::filesystem;
  LiquefactionResult res;
  res.spec = &s;
  for (const auto& ser : s.series) {
    LiquefactionSeries out;
    out.label = ser.label;
    for (const auto& name : ser.runs) {
      LiquefactionPoint p;
      p.run = name;
      p.n_cycles = kNaN;
      const RunSpec& run = spec.run(name);
      const int k = first_cyclic_stage(run.input);
      const auto it = outcomes.find(name);
      if (k < 0) {
        p.criterion = "no cyclic stage (\"q\" or \"tau\" with two targets)";
      } else if (it == outcomes.end() || !it->second.available) {
        p.criterion = "no output";
      } else {
        const RunOutcome& o = it->second;
        p.status = o.status;
        const Json& st = run.input["loading"][k];
        const bool triaxial = st.contains("q");
        p.test = triaxial ? "triaxial" : "simple_shear";
        const Json& t = st[triaxial ? "q" : "tau"];
        const double amp = 0.5 * std::abs(t[0].get<double>() - t[1].get<double>());
        // State at the stage start: the last row of the previous stage (row 0 for stage 1).
        const auto& stage = o.table.column("stage");
        std::size_t row = 0;
        for (std::size_t i = 0; i < stage.size(); ++i)
          if (stage[i] <= k) row = i;
        p.p0 = triaxial ? o.table.column("p")[row] : -o.table.column("sig_yy")[row];
        p.csr = triaxial ? amp / (2.0 * p.p0) : amp / p.p0;
        const Json& ms = o.meta["stages"];
        if (ms.is_array() && ms.size() > static_cast<std::size_t>(k) && ms[k].contains("stop")) {
          p.reached = true;
          p.n_cycles = ms[k]["stop"]["cycles"].get<double>();
          p.criterion = ms[k]["stop"]["reason"].get<std::string>();
        } else {
          p.criterion = o.status == "completed" ? "not reached in the cycles run"
                                                : "run " + o.status + ": " + o.message;
        }
        const std::string cy = (fs::path(o.output_dir) / "cycles.csv").string();
        if (fs::is_regular_file(cy)) {
          const Table c = Table::read_csv(cy);
          const auto& da = c.column(triaxial ? "da_eps_a" : "da_gamma");
          const auto& pm = c.column("p_min");
          const auto& cs = c.column("stage");
          const auto& complete = c.column("complete");
          p.p_min_ratio = 1.0;
          const double p_start = o.table.column("p")[row];
          for (std::size_t i = 0; i < c.rows(); ++i) {
            if (cs[i] != k + 1) continue;
            p.da_max = std::max(p.da_max, da[i]);
            p.p_min_ratio = std::min(p.p_min_ratio, pm[i] / p_start);
            if (complete[i] == 1.0) p.cycles_run += 1.0;
          }
        }
      }
      out.points.push_back(p);
    }
    res.series.push_back(std::move(out));
  }
  return res;
}

std::vector<LabMisfit> lab_misfits(const ReportSpec& spec,
                                   const std::map<std::string, RunOutcome>& outcomes) {
  std::vector<LabMisfit> out;
  for (const RunSpec& run : spec.runs) {
    if (run.program != Program::elementtest || !run.input.contains("loading")) continue;
    const Json& l = run.input["loading"];
    if (!l.is_array()) continue;
    const auto it = outcomes.find(run.name);
    for (std::size_t k = 0; k < l.size(); ++k) {
      if (!l[k].contains("lab_data") || !l[k]["lab_data"].is_string()) continue;
      if (it == outcomes.end() || !it->second.available) continue;
      const RunOutcome& o = it->second;
      // elementtest resolved the file (absolute) in meta.json's input.
      const std::string file = o.meta["input"]["loading"][k]["lab_data"].get<std::string>();
      const Table lab = Table::read_csv(file);
      if (lab.names().size() < 2 || !o.table.has(lab.names()[0])) continue;
      const std::string xname = lab.names()[0];
      // Model rows of stage k+1, with the stage's start row.
      const auto& stage = o.table.column("stage");
      std::vector<std::size_t> rows;
      for (std::size_t i = 0; i < stage.size(); ++i)
        if (stage[i] == static_cast<double>(k + 1) ||
            (i + 1 < stage.size() && stage[i + 1] == static_cast<double>(k + 1) &&
             stage[i] != stage[i + 1]))
          rows.push_back(i);
      const auto& mx = o.table.column(xname);
      for (std::size_t c = 1; c < lab.names().size(); ++c) {
        const std::string& q = lab.names()[c];
        if (!o.table.has(q)) continue;
        const auto& my = o.table.column(q);
        LabMisfit m;
        m.run = run.name;
        m.file = file;
        m.x = xname;
        m.quantity = q;
        m.stage = static_cast<int>(k + 1);
        double sum = 0.0;
        for (std::size_t i = 0; i < lab.rows(); ++i) {
          const double x = lab.column(xname)[i], y = lab.column(q)[i];
          if (!std::isfinite(x) || !std::isfinite(y)) continue;
          for (std::size_t j = 0; j + 1 < rows.size(); ++j) {
            const double x0 = mx[rows[j]], x1 = mx[rows[j + 1]];
            if (!((x - x0) * (x - x1) <= 0.0) || x0 == x1) continue;
            const double w = (x - x0) / (x1 - x0);
            const double model = (1.0 - w) * my[rows[j]] + w * my[rows[j + 1]];
            const double d = model - y;
            sum += d * d;
            m.max = std::max(m.max, std::abs(d));
            m.scale = std::max(m.scale, std::abs(y));
            ++m.points;
            break;
          }
        }
        m.rms = m.points ? std::sqrt(sum / static_cast<double>(m.points)) : kNaN;
        if (!m.points) m.max = kNaN;
        out.push_back(m);
      }
    }
  }
  return out;
}

}  // namespace geo::report
