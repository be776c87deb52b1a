#include "agent/vision/segmentation.h"

#include <gtest/gtest.h>

namespace {

using agent::SegmentClass;
using agent::SegmentMap;

// background above row `horizon`, field below, one line row at `line_row`
SegmentMap map_with(int width, int height, int horizon, int line_row) {
  SegmentMap m{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height)};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      SegmentClass c = y < horizon ? SegmentClass::Background : SegmentClass::Field;
      if (y == line_row) c = SegmentClass::Line;
      m.class_id[y * width + x] = static_cast<std::uint8_t>(c);
    }
  return m;
}

TEST(Segmentation, FieldBoundaryIsWhereTheFieldStarts) {
  SegmentMap m = map_with(8, 12, 4, 9);
  // a speck of field in the background and a gap of background below the horizon
  m.class_id[1 * 8 + 2] = static_cast<std::uint8_t>(SegmentClass::Field);
  m.class_id[5 * 8 + 5] = static_cast<std::uint8_t>(SegmentClass::Background);
  agent::SegmentationParams params;
  params.boundary_run_cells = 2;
  const std::vector<double> rows = agent::field_boundary_rows(m, params);
  ASSERT_EQ(rows.size(), 8u);
  for (int x = 0; x < 8; ++x) EXPECT_EQ(rows[x], x == 5 ? 6.0 : 4.0) << x;
  const auto points = agent::field_boundary_points(m, params);
  ASSERT_EQ(points.size(), 8u);
  EXPECT_DOUBLE_EQ(points[3].x(), 3.5);
  EXPECT_DOUBLE_EQ(points[3].y(), 4.0);
}

TEST(Segmentation, ColumnWithoutFieldHasNoBoundaryPoint) {
  SegmentMap m = map_with(4, 6, 2, -1);
  for (int y = 0; y < 6; ++y) m.class_id[y * 4 + 1] = static_cast<std::uint8_t>(SegmentClass::Background);
  const auto points = agent::field_boundary_points(m, {});
  ASSERT_EQ(points.size(), 3u);
  for (const auto& p : points) EXPECT_NE(p.x(), 1.5);
}

TEST(Segmentation, LinePointsBelowTheBoundaryOnly) {
  SegmentMap m = map_with(10, 12, 4, 8);
  m.class_id[1 * 10 + 3] = static_cast<std::uint8_t>(SegmentClass::Line);  // above the field: not a field line
  agent::SegmentationParams params;
  params.line_stride = 1;
  auto points = agent::line_points(m, params);
  ASSERT_EQ(points.size(), 10u);
  for (const auto& p : points) EXPECT_DOUBLE_EQ(p.y(), 8.5);
  params.line_stride = 3;
  points = agent::line_points(m, params);
  EXPECT_EQ(points.size(), 4u);
}

TEST(Segmentation, ConvexEdgeBridgesWhatStandsOnTheField) {
  // a convex rim (a hill in the image: y down) with a dip of 5 where a robot hides the turf
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i <= 10; ++i) {
    const double rim = 0.1 * (i - 5) * (i - 5);
    points.emplace_back(i, rim + (i >= 6 && i <= 7 ? 5.0 : 0.0));
  }
  const std::vector<double> edge = agent::convex_edge(points);
  ASSERT_EQ(edge.size(), points.size());
  for (int i = 0; i <= 10; ++i) {
    const double rim = 0.1 * (i - 5) * (i - 5);
    if (i <= 5 || i >= 8) EXPECT_NEAR(edge[i], rim, 1e-12) << i;  // the rim where nothing stands
    EXPECT_LE(edge[i], points[i].y() + 1e-12) << i;              // never below the boundary
  }
  // across the dip: the chord from the rim at 5 (0) to the rim at 8 (0.9)
  EXPECT_NEAR(edge[6], 0.3, 1e-12);
  EXPECT_NEAR(edge[7], 0.6, 1e-12);
}

TEST(Segmentation, LowestBackgroundRunPerColumn) {
  // field from row 2; column 1: a robot's leg (rows 5-7) and its foot lower (rows 9-10);
  // column 2: hidden from row 4 to the bottom; column 3: a single background cell (too short)
  SegmentMap m = map_with(5, 12, 2, -1);
  const auto set = [&](int x, int y) { m.class_id[y * 5 + x] = static_cast<std::uint8_t>(SegmentClass::Background); };
  for (int y = 5; y <= 7; ++y) set(1, y);
  for (int y = 9; y <= 10; ++y) set(1, y);
  for (int y = 4; y < 12; ++y) set(2, y);
  set(3, 6);
  const std::vector<double> from(5, 2.0);
  const std::vector<agent::ColumnRun> runs = agent::lowest_background_runs(m, from, 2);
  ASSERT_EQ(runs.size(), 5u);
  EXPECT_EQ(runs[0].top, -1);
  EXPECT_EQ(runs[1].top, 9);
  EXPECT_EQ(runs[1].bottom, 11);
  EXPECT_EQ(runs[2].top, 4);
  EXPECT_EQ(runs[2].bottom, 12);  // reaches the bottom edge
  EXPECT_EQ(runs[3].top, -1);
  // the sky above the field's edge is not searched
  EXPECT_EQ(agent::lowest_background_runs(m, std::vector<double>(5, 0.0), 2)[0].top, 0);
  EXPECT_EQ(agent::lowest_background_runs(m, std::vector<double>(5, 0.0), 2)[0].bottom, 2);
}

}  // namespace
