#include "isc/descriptor/assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "isc/core/cancel.h"
#include "isc/core/exceptions.h"

// Written here because Debian packages no maintained C++ solver for real
// costs: dlib's max_cost_assignment takes square integer matrices only,
// and LEMON and OR-tools are not packaged.

namespace isc {

Assignment min_cost_assignment(const CostMatrix& cost) {
  const auto n = static_cast<int>(cost.rows()), m = static_cast<int>(cost.cols());
  if (n > m)
    throw InvalidInput("assignment: " + std::to_string(n) + " rows but only " + std::to_string(m) +
                       " columns (needs rows <= columns; transpose the costs)");
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      if (!std::isfinite(cost(i, j)))
        throw InvalidInput("assignment: cost (" + std::to_string(i) + ", " + std::to_string(j) + ") is not finite");

  constexpr double inf = std::numeric_limits<double>::infinity();
  // Dual potentials u (rows), v (columns): reduced costs c − u − v stay >= 0
  // on every edge and are 0 on assigned ones.
  std::vector<double> u(n, 0.0), v(m, 0.0);
  std::vector<double> path_cost(m);
  std::vector<int> row_of(m, -1), col_of(n, -1);
  std::vector<int> previous_row(m, -1), remaining(m);
  std::vector<char> row_seen(n), col_seen(m);

  for (int row = 0; row < n; ++row) {
    check_cancelled();  // a shortest-path search per row
    // Dijkstra over the reduced costs from `row` to the nearest free column.
    std::fill(path_cost.begin(), path_cost.end(), inf);
    std::fill(row_seen.begin(), row_seen.end(), 0);
    std::fill(col_seen.begin(), col_seen.end(), 0);
    // Kept in ascending order, so that ties go to the lowest column index.
    int left = m;
    for (int j = 0; j < m; ++j) remaining[j] = j;
    double reached = 0.0;
    int i = row, sink = -1;
    while (sink < 0) {
      row_seen[i] = 1;
      const double* c = cost.data() + static_cast<std::ptrdiff_t>(i) * m;
      const double ui = u[i];
      int best = -1;
      double lowest = inf;
      for (int k = 0; k < left; ++k) {
        const int j = remaining[k];
        const double r = reached + c[j] - ui - v[j];
        double& pc = path_cost[j];
        if (r < pc) {
          pc = r;
          previous_row[j] = i;
        }
        if (pc < lowest || (pc == lowest && best >= 0 && row_of[j] < 0 && row_of[remaining[best]] >= 0)) {
          lowest = pc;
          best = k;
        }
      }
      if (best < 0 || !std::isfinite(lowest)) throw SolverError("assignment: no augmenting path (costs too large?)");
      reached = lowest;
      const int j = remaining[best];
      col_seen[j] = 1;
      // Remove j, keeping the order of the rest.
      for (int k = best; k + 1 < left; ++k) remaining[k] = remaining[k + 1];
      --left;
      if (row_of[j] < 0)
        sink = j;
      else
        i = row_of[j];
    }
    // Update the potentials along the shortest-path tree.
    u[row] += reached;
    for (int r = 0; r < n; ++r)
      if (row_seen[r] && r != row) u[r] += reached - path_cost[col_of[r]];
    for (int j = 0; j < m; ++j)
      if (col_seen[j]) v[j] -= reached - path_cost[j];
    // Augment: flip the assignments along the path back to `row`.
    for (int j = sink;;) {
      const int r = previous_row[j];
      row_of[j] = r;
      std::swap(col_of[r], j);
      if (r == row) break;
    }
  }

  Assignment result;
  result.column = col_of;
  for (int r = 0; r < n; ++r) result.cost += cost(r, col_of[r]);
  return result;
}

}  // namespace isc
