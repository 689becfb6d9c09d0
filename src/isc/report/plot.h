#pragma once
// The pictures of a classification metric comparison: a bar chart of one
// value per metric and a confusion-matrix heat map. Drawn with OpenCV's
// Hershey font, so the same input gives the same bytes on every machine.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "isc/report/png.h"  // write_png, for the pictures made here

namespace isc {

/// Bar chart of one value per label (e.g. error rate per metric), values in [0, 1]
/// drawn on a 0..1 axis with gridlines at 0.25 steps and labelled ticks, each bar labelled with its
/// name below and its value (as a percentage with one decimal, e.g. "15.0%") above; a title on top.
/// Returns a CV_8UC3 image (white background), deterministic bytes. Throws InvalidInput if the sizes
/// differ, the list is empty, or a value is not finite or outside [0, 1].
///
/// The plot area is framed by a black (0, 0, 0) box whose top edge is the
/// value 1 and bottom edge the value 0; bars are filled with BGR
/// (180, 119, 31) and a bar of value 1 reaches the top edge, a bar of value 0
/// is not drawn. Names wider than a bar slot are written vertically; names
/// longer than 24 characters are shortened with "..".
cv::Mat bar_chart(const std::vector<std::string>& labels, const std::vector<double>& values, const std::string& title);

/// Confusion matrix heat map: counts[i][j] = meshes of true class i predicted as class j
/// (rows true, columns predicted), square, classes.size() rows. Each cell coloured by its row-normalized
/// fraction (white for 0 to a strong colour for 1), its count written inside (omitted when 0), class
/// names on both axes (column names rotated or abbreviated so 20 classes with names up to 10 characters
/// stay readable; axis captions "true" and "predicted"), a title on top. Returns CV_8UC3.
/// Throws InvalidInput for a non-square matrix, size mismatch, negative counts, or no classes.
///
/// The fill is interpolated linearly from white (255, 255, 255) to BGR
/// (107, 48, 8); a row without any meshes is all white. Column names are
/// written vertically unless every name fits in a cell.
cv::Mat confusion_heatmap(const std::vector<std::string>& classes, const std::vector<std::vector<int>>& counts,
                          const std::string& title);

}  // namespace isc
