#pragma once
// Colour-coding a scalar per vertex, as the report's figures do.

#include <Eigen/Core>

namespace isc {

/// #V by 3 RGB colours, 0..255 (the same type as mesh_io.h's VertexColors).
using RgbColors = Eigen::Matrix<unsigned char, Eigen::Dynamic, 3>;

/// Maps values linearly from [min, max] of `values` onto the colour ramp
/// blue → green → yellow → red (stops at 0, 1/3, 2/3, 1). A constant input
/// maps to blue. Non-finite values map to mid grey (128, 128, 128).
RgbColors blue_green_yellow_red(const Eigen::VectorXd& values);

}  // namespace isc
