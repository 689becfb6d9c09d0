// The colour ramp of the coloured meshes (hks, match --ply): its four stops
// exactly, linear between them, the range taken from the values, and the
// cases without a range.

#include "isc/report/colormap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace isc {
namespace {

Eigen::Vector3i rgb(const RgbColors& c, Eigen::Index i) { return c.row(i).cast<int>().transpose(); }

TEST(Colormap, TheStopsAreBlueGreenYellowRed) {
  Eigen::VectorXd v(4);
  v << 0.0, 1.0, 2.0, 3.0;  // 0, 1/3, 2/3 and 1 of the range
  const RgbColors c = blue_green_yellow_red(v);
  EXPECT_EQ(rgb(c, 0), Eigen::Vector3i(0, 0, 255));
  EXPECT_EQ(rgb(c, 1), Eigen::Vector3i(0, 255, 0));
  EXPECT_EQ(rgb(c, 2), Eigen::Vector3i(255, 255, 0));
  EXPECT_EQ(rgb(c, 3), Eigen::Vector3i(255, 0, 0));
}

TEST(Colormap, LinearBetweenStopsAndTheSameForAnAffineCopy) {
  Eigen::VectorXd v(5);
  v << 0.0, 0.5, 1.5, 2.25, 3.0;  // halfway blue-green, green-yellow; a quarter yellow-red
  const RgbColors c = blue_green_yellow_red(v);
  EXPECT_EQ(rgb(c, 1), Eigen::Vector3i(0, 128, 128));  // 127.5 rounds away from zero
  EXPECT_EQ(rgb(c, 2), Eigen::Vector3i(128, 255, 0));
  EXPECT_EQ(rgb(c, 3), Eigen::Vector3i(255, 191, 0));  // 255 − 0.75·255 = 63.75 off: 191.25
  // Only the position in the range counts.
  const RgbColors moved = blue_green_yellow_red((v.array() * 1e6 - 42.0).matrix());
  EXPECT_EQ(moved, c);
}

TEST(Colormap, NoRangeIsBlueAndNotANumberIsGrey) {
  const RgbColors flat = blue_green_yellow_red(Eigen::VectorXd::Constant(3, 7.0));
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_EQ(rgb(flat, i), Eigen::Vector3i(0, 0, 255));
  Eigen::VectorXd v(4);
  v << 1.0, std::numeric_limits<double>::quiet_NaN(), 2.0, std::numeric_limits<double>::infinity();
  const RgbColors c = blue_green_yellow_red(v);
  EXPECT_EQ(rgb(c, 0), Eigen::Vector3i(0, 0, 255));  // the range is that of the finite values
  EXPECT_EQ(rgb(c, 2), Eigen::Vector3i(255, 0, 0));
  EXPECT_EQ(rgb(c, 1), Eigen::Vector3i(128, 128, 128));
  EXPECT_EQ(rgb(c, 3), Eigen::Vector3i(128, 128, 128));
  EXPECT_EQ(blue_green_yellow_red(Eigen::VectorXd()).rows(), 0);
}

}  // namespace
}  // namespace isc
