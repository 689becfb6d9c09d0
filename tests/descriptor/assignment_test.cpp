#include "isc/descriptor/assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <set>

#include "isc/core/exceptions.h"

namespace isc {
namespace {

/// The oracle: the least total over every injective map of rows to columns.
double brute_force_cost(const CostMatrix& c) {
  const int n = static_cast<int>(c.rows()), m = static_cast<int>(c.cols());
  std::vector<int> columns(static_cast<std::size_t>(m));
  std::iota(columns.begin(), columns.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  // Every permutation of the m columns; the first n are the rows' choices.
  do {
    double total = 0.0;
    for (int i = 0; i < n; ++i) total += c(i, columns[static_cast<std::size_t>(i)]);
    best = std::min(best, total);
  } while (std::next_permutation(columns.begin(), columns.end()));
  return best;
}

void expect_valid(const CostMatrix& c, const Assignment& a) {
  ASSERT_EQ(a.column.size(), static_cast<std::size_t>(c.rows()));
  std::set<int> used;
  double total = 0.0;
  for (int i = 0; i < c.rows(); ++i) {
    const int j = a.column[static_cast<std::size_t>(i)];
    ASSERT_GE(j, 0);
    ASSERT_LT(j, c.cols());
    EXPECT_TRUE(used.insert(j).second) << "column " << j << " assigned twice";
    total += c(i, j);
  }
  EXPECT_DOUBLE_EQ(a.cost, total);
}

CostMatrix random_costs(int n, int m, std::mt19937& rng, int levels) {
  // levels > 0: integers in [0, levels) (many ties); 0: continuous in [-1, 1).
  CostMatrix c(n, m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      c(i, j) = levels > 0 ? static_cast<double>(rng() % static_cast<unsigned>(levels))
                           : static_cast<double>(rng()) / 2147483648.0 - 1.0;
  return c;
}

TEST(Assignment, MatchesBruteForceOnRandomSquareCosts) {
  std::mt19937 rng(1);
  for (int n = 1; n <= 7; ++n)
    for (int trial = 0; trial < 20; ++trial) {
      const CostMatrix c = random_costs(n, n, rng, 0);
      const Assignment a = min_cost_assignment(c);
      expect_valid(c, a);
      EXPECT_NEAR(a.cost, brute_force_cost(c), 1e-12) << "n = " << n << ", trial " << trial;
    }
}

TEST(Assignment, MatchesBruteForceWithTiesAndDegenerateCosts) {
  std::mt19937 rng(2);
  for (int n = 1; n <= 7; ++n)
    for (int levels : {1, 2, 3}) {
      for (int trial = 0; trial < 10; ++trial) {
        const CostMatrix c = random_costs(n, n, rng, levels);
        const Assignment a = min_cost_assignment(c);
        expect_valid(c, a);
        EXPECT_DOUBLE_EQ(a.cost, brute_force_cost(c)) << "n = " << n << ", levels " << levels;
      }
    }
  // All equal: any permutation is optimal; the rule picks the identity.
  const CostMatrix same = CostMatrix::Constant(5, 5, 3.0);
  const Assignment a = min_cost_assignment(same);
  EXPECT_EQ(a.column, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_DOUBLE_EQ(a.cost, 15.0);
  // A rank-one sum c_ij = x_i + y_j: every assignment costs the same.
  CostMatrix sum(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) sum(i, j) = i * 10.0 + j;
  EXPECT_DOUBLE_EQ(min_cost_assignment(sum).cost, 150.0 + 15.0);
}

TEST(Assignment, MatchesBruteForceOnRectangularCosts) {
  std::mt19937 rng(3);
  for (int n = 0; n <= 5; ++n)
    for (int m = std::max(n, 1); m <= 7; ++m)
      for (int levels : {0, 2}) {
        const CostMatrix c = random_costs(n, m, rng, levels);
        const Assignment a = min_cost_assignment(c);
        expect_valid(c, a);
        EXPECT_NEAR(a.cost, n == 0 ? 0.0 : brute_force_cost(c), 1e-12) << n << " x " << m;
      }
}

TEST(Assignment, IdentityWhenTheDiagonalIsFree) {
  std::mt19937 rng(4);
  CostMatrix c = random_costs(40, 40, rng, 0).array().abs() + 0.01;
  c.diagonal().setZero();
  const Assignment a = min_cost_assignment(c);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(a.column[static_cast<std::size_t>(i)], i);
  EXPECT_EQ(a.cost, 0.0);
  // A shuffled diagonal is found too.
  std::vector<int> perm(40);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  CostMatrix p(40, 40);
  for (int i = 0; i < 40; ++i) p.row(i) = c.row(perm[static_cast<std::size_t>(i)]);
  const Assignment b = min_cost_assignment(p);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(b.column[static_cast<std::size_t>(i)], perm[static_cast<std::size_t>(i)]);
}

TEST(Assignment, DeterministicAndOptimalAgainstLargerPerturbation) {
  std::mt19937 rng(5);
  const CostMatrix c = random_costs(200, 260, rng, 5);
  const Assignment a = min_cost_assignment(c), b = min_cost_assignment(c);
  expect_valid(c, a);
  EXPECT_EQ(a.column, b.column);
  // No pair swap improves it (a necessary condition of optimality).
  for (int i = 0; i < 200; ++i)
    for (int k = i + 1; k < 200; ++k) {
      const int ji = a.column[static_cast<std::size_t>(i)], jk = a.column[static_cast<std::size_t>(k)];
      EXPECT_LE(c(i, ji) + c(k, jk), c(i, jk) + c(k, ji));
    }
}

TEST(Assignment, RefusesBadInput) {
  EXPECT_THROW(min_cost_assignment(CostMatrix::Zero(3, 2)), InvalidInput);
  CostMatrix nan = CostMatrix::Zero(2, 2);
  nan(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(min_cost_assignment(nan), InvalidInput);
  CostMatrix inf = CostMatrix::Zero(2, 3);
  inf(0, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(min_cost_assignment(inf), InvalidInput);
  EXPECT_TRUE(min_cost_assignment(CostMatrix(0, 4)).column.empty());
}

}  // namespace
}  // namespace isc
