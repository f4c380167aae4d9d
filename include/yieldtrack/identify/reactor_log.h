// A reactor log: the dilution the pump applied and the yield measured, row by
// row, as the fit reads it.
//   D(t) = D_j for t_j <= t < t_{j+1}          (zero-order hold, as a pump log records it)
//   theta_i = int_{t_0}^{t_i} D = sum_{j<i} D_j (t_{j+1} - t_j)   (exact for that hold)
// Times are measured from the first row: tau_i = t_i - t_0, where the
// culture's age profile is the experiment's initial profile x0. A row without
// a measurement has y = NaN (an empty cell).
//
// Thread safety: a value type and pure functions; safe to share read-only and
// to call from any thread.
#pragma once

#include <string>
#include <vector>

namespace yieldtrack {

struct ReactorLog {
  // Where the data came from: a file name ("run1.csv"), or "data" for data
  // given inline; `path` is the JSON path that named it ("data", "data[1].path").
  std::string source = "data", path = "data";
  std::vector<double> t;         // strictly increasing
  std::vector<double> dilution;  // D_j, applied from t_j until t_{j+1}
  std::vector<double> y;         // measured yield, NaN where nothing was measured
  // The file row of each entry (the header is row 1); empty for data not
  // read from a file, whose entries are named by index (data.y[3]).
  std::vector<int> rows;

  std::size_t size() const { return t.size(); }
  // Where entry i of `column` ("t", "D", "y") is, for messages:
  // "data: run1.csv, row 5, column y" (a file) or "data.y[3]" (inline).
  std::string field(std::size_t i, const std::string& column) const;
  // The indices of the rows with a measurement (finite y).
  std::vector<std::size_t> measured() const;
};

// theta_i = int_{t_0}^{t_i} D for every row (theta_0 = 0), zero-order hold.
std::vector<double> cumulative_dilution(const ReactorLog& log);

// Throws InputError(log.field(i, column), value, rule) at the first entry that
// breaks a rule: t finite and strictly increasing; D finite and inside
// [dilution_min, dilution_max] (the model's dilution_bounds); y finite and
// positive or NaN (not measured); at least two rows and one measurement.
void check_reactor_log(const ReactorLog& log, double dilution_min, double dilution_max);

}  // namespace yieldtrack
