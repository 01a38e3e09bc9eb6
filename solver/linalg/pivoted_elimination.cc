#include "solver/linalg/pivoted_elimination.h"

#include <cmath>
#include <cstdint>
#include <tuple>

namespace gimbal {

namespace {
struct Entry {
  int col;
  double value;
};
}  // namespace

PivotSequence eliminate_with_full_pivoting(const SpMat& A, const VecX& col_scale, double rank_tolerance,
                                           double threshold) {
  const int m = static_cast<int>(A.rows()), n = static_cast<int>(A.cols());
  // The active submatrix by rows (entries of active columns only) and, per column, the rows that
  // have an entry there (rows may be stale once pivoted; col_count counts the live ones).
  std::vector<std::vector<Entry>> rows(m);
  std::vector<std::vector<int>> col_rows(n);
  std::vector<int> col_count(n, 0);
  for (int c = 0; c < A.outerSize(); ++c)
    for (SpMat::InnerIterator it(A, c); it; ++it) {
      const double v = it.value() * (col_scale.size() ? col_scale[c] : 1.0);
      rows[it.row()].push_back({c, v});
      col_rows[c].push_back(static_cast<int>(it.row()));
      ++col_count[c];
    }
  std::vector<char> row_active(m, 1);
  std::vector<int> where(n, -1);  // scratch: column -> index in the row being updated
  PivotSequence seq;
  double first_pivot = 0;
  for (int step = 0; step < std::min(m, n); ++step) {
    double amax = 0;
    for (int i = 0; i < m; ++i)
      if (row_active[i])
        for (const Entry& e : rows[i]) amax = std::max(amax, std::abs(e.value));
    if (step == 0) first_pivot = amax;
    if (amax == 0 || amax <= rank_tolerance * first_pivot) break;
    // Least Markowitz cost among the entries within the threshold of the largest; ties go to the
    // larger magnitude, then the lower column and row (deterministic).
    int pi = -1, pj = -1;
    double pv = 0;
    std::tuple<int64_t, double, int, int> best{INT64_MAX, 0, 0, 0};
    for (int i = 0; i < m; ++i) {
      if (!row_active[i]) continue;
      const int64_t r = static_cast<int64_t>(rows[i].size()) - 1;
      for (const Entry& e : rows[i]) {
        const double a = std::abs(e.value);
        if (a < threshold * amax) continue;
        const std::tuple<int64_t, double, int, int> key{r * (col_count[e.col] - 1), -a, e.col, i};
        if (key < best) {
          best = key;
          pi = i;
          pj = e.col;
          pv = e.value;
        }
      }
    }
    // Eliminate column pj from every other live row: row_k −= (a_kj / a_ij) row_i.
    for (int k : col_rows[pj]) {
      if (!row_active[k] || k == pi) continue;
      std::vector<Entry>& rk = rows[k];
      size_t at = rk.size();
      for (size_t e = 0; e < rk.size(); ++e)
        if (rk[e].col == pj) at = e;
      if (at == rk.size()) continue;
      const double f = rk[at].value / pv;
      rk[at] = rk.back();
      rk.pop_back();
      --col_count[pj];
      for (size_t e = 0; e < rk.size(); ++e) where[rk[e].col] = static_cast<int>(e);
      for (const Entry& e : rows[pi]) {
        if (e.col == pj) continue;
        if (where[e.col] >= 0) {
          rk[where[e.col]].value -= f * e.value;
        } else {  // fill-in
          where[e.col] = static_cast<int>(rk.size());
          rk.push_back({e.col, -f * e.value});
          col_rows[e.col].push_back(k);
          ++col_count[e.col];
        }
      }
      for (const Entry& e : rk) where[e.col] = -1;
    }
    for (const Entry& e : rows[pi]) --col_count[e.col];
    rows[pi].clear();
    row_active[pi] = 0;
    seq.rows.push_back(pi);
    seq.cols.push_back(pj);
  }
  return seq;
}

}  // namespace gimbal
