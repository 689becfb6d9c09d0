#pragma once
// Minimum-cost one-to-one assignment (the linear assignment problem): the
// Hungarian method in its shortest-augmenting-path form (Jonker–Volgenant;
// the variant of Crouse 2016, which SciPy's linear_sum_assignment uses).

#include <Eigen/Core>
#include <vector>

namespace isc {

/// n by m costs, row i to column j at (i, j); row-major, because the solver
/// reads one row at a time.
using CostMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Assignment {
  /// n entries: column[i] is the column assigned to row i, all distinct.
  std::vector<int> column;
  /// Σ_i cost(i, column[i]), summed in row order.
  double cost = 0.0;
};

/// An assignment of every row of `cost` (n by m, n ≤ m; rows are the smaller
/// side, m − n columns stay free) to its own column with the least total
/// cost. O(n²·m) time, O(n + m) memory besides the matrix.
///
/// Deterministic: rows are added in index order; each shortest-path step
/// takes the column of least reduced cost, on a tie a free column, then the
/// lowest index. Among several optimal assignments the one returned is thus
/// fixed by the matrix alone (the same bytes give the same answer). Costs may
/// be negative. n = 0 gives an empty assignment of cost 0.
///
/// Throws InvalidInput for n > m or a cost that is not finite.
Assignment min_cost_assignment(const CostMatrix& cost);

}  // namespace isc
