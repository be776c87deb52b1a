// Segmentation post-processing: from the network's class per cell (background, field, line) to
// line points and the field boundary, in cell units (see heatmap_peaks.h).
#pragma once

#include "robots/config/config.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace agent {

enum class SegmentClass : std::uint8_t { Background = 0, Field = 1, Line = 2 };

/// The network's segmentation: a SegmentClass per cell, row-major, top row first.
struct SegmentMap {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> class_id;

  SegmentClass at(int x, int y) const {
    return static_cast<SegmentClass>(class_id[static_cast<std::size_t>(y) * width + x]);
  }
};

struct SegmentationParams {
  /// The field starts where this many cells in a row down a column are field or line.
  int boundary_run_cells = 3;
  /// Every n-th line cell (row-major) becomes a line point; 1 keeps all.
  int line_stride = 2;

  template <class V>
  void visit(V& v) {
    v("boundary_run_cells", boundary_run_cells, config::Range{1, 100});
    v("line_stride", line_stride, config::Range{1, 1000});
  }
};

/// Per column, the row (cells, the top edge of a cell) where the field starts from the top:
/// the first run of `boundary_run_cells` field-or-line cells. A column without one gets the
/// image's height (no field seen).
std::vector<double> field_boundary_rows(const SegmentMap& map, const SegmentationParams& params);

/// The boundary as points (column centre, boundary row), left to right, for columns that see
/// field.
std::vector<Eigen::Vector2d> field_boundary_points(const SegmentMap& map, const SegmentationParams& params);

/// The field's own edge under a field boundary given as points left to right (x increasing,
/// y down) in a pinhole (undistorted) image: the projection of a convex region's rim is a convex
/// function of x, and what stands on the field only pushes the boundary down, so the edge is the
/// greatest convex minorant of the points. Returns its y at each point.
std::vector<double> convex_edge(const std::vector<Eigen::Vector2d>& points);

/// The lowest run of background cells in one column.
struct ColumnRun {
  int top = -1;     ///< first row of the run; -1: no run
  int bottom = -1;  ///< one past its last row: the map's height when it reaches the bottom edge
};

/// Per column, the lowest run of at least `min_run` background cells at or below `from_row[x]`
/// (cells; rounded down), e.g. the field's edge: what stands on the field, or hides it up to
/// the bottom of the image.
std::vector<ColumnRun> lowest_background_runs(const SegmentMap& map, const std::vector<double>& from_row, int min_run);

/// Centres of the line cells below the field boundary (lines beyond it are not on the field),
/// row-major, every `line_stride`-th.
std::vector<Eigen::Vector2d> line_points(const SegmentMap& map, const SegmentationParams& params);

}  // namespace agent
