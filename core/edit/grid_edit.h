// Operator corrections on an OccupancyGrid: a brush stroke, a line, and "close the gaps along
// a crop row". Geometry is in the map frame [m], not in cells, so an edit still lands on the
// same ground after a re-run changes the grid's size or origin.
//
// Which cells an edit covers (the unit tests pin these rules down cell by cell):
// - stroke / line: every cell the polyline passes through (grid traversal, so a thin line
//   stays connected) and every cell whose centre is within `radius` of the polyline.
// - close_row_gaps: the cells whose centres lie inside `polygon` are grouped into lanes
//   parallel to the row direction (one lane per cell row for an axis-aligned direction); in
//   each lane, a run of non-occupied cells between two occupied ones is filled (set to 100)
//   when the empty stretch between those occupied cells' centres, minus one cell, is at most
//   `max_gap`. Open ends (no occupied cell beyond them) are never filled.
// A cell counts as occupied at >= kOccupiedThreshold, map_server's default occupied_thresh.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "edit/lane_edit.h"
#include "model/occupancy_grid.h"
#include "model/pose_graph_2d.h"

namespace agrimap::edit {

constexpr std::int8_t kOccupiedThreshold = 65;  // [%] occupancy counted as occupied

enum class CellValue { kOccupied, kFree, kUnknown };
std::int8_t cell_value(CellValue v);  // 100, 0, -1
const char* value_name(CellValue v);  // "occupied", "free", "unknown"
std::optional<CellValue> parse_value_name(const std::string& name);

// A brush stroke: the cells along a polyline of one or more points.
struct StrokeEdit {
  std::vector<Eigen::Vector2d> points;  // map frame [m]
  double radius = 0.0;                  // [m] brush radius, >= 0
  CellValue value = CellValue::kOccupied;
};

// A straight line from `from` to `to`, drawn like a two-point stroke.
struct LineEdit {
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // [m]
  double radius = 0.0;                                                           // [m] >= 0
  CellValue value = CellValue::kOccupied;
};

// Fills the gaps of a crop row up to `max_gap` long, inside a row polygon.
struct RowGapEdit {
  std::vector<Eigen::Vector2d> polygon;  // map frame [m], >= 3 vertices, implicitly closed
  double max_gap = 0.5;                  // [m] longest gap that is closed, > 0
  std::optional<double> direction;       // [rad] row direction in the map frame; absent:
                                         // the polygon's long axis (row_direction())
};

// LaneEdit (lane_edit.h) edits a LaneGraph product, PoseConstraintEdit (constraint_edit.h) is
// an input of a pose-graph step; the others edit an OccupancyGrid.
using EditOp = std::variant<StrokeEdit, LineEdit, RowGapEdit, LaneEdit, PoseConstraintEdit>;

// One edit on one product, named as the pipeline names it (e.g. "map").
struct Edit {
  std::string product;
  EditOp op;
};

// "stroke", "line", "close_row_gaps" or the lane edit's lane_kind_name().
const char* kind_name(const EditOp& op);
// "stroke on 'map'", for messages.
std::string describe(const Edit& e);

// The long axis of a polygon [rad, in (-pi/2, pi/2]] from its area moments.
double row_direction(const std::vector<Eigen::Vector2d>& polygon);

// One changed cell: enough to undo it.
struct CellChange {
  std::size_t index = 0;  // row-major cell index
  std::int8_t before = 0, after = 0;
};

struct ApplyResult {
  std::size_t covered = 0;          // cells of the grid the edit's shape covers
  std::vector<CellChange> changes;  // the cells whose value changed
};

// Applies `op` to `grid` in place. covered == 0 means the edit lies outside the grid (or is a
// LaneEdit, which no grid covers).
ApplyResult apply_edit(const EditOp& op, OccupancyGrid& grid);
// Undoes `changes` (from apply_edit on the same grid), last change first.
void revert_changes(const std::vector<CellChange>& changes, OccupancyGrid& grid);

}  // namespace agrimap::edit
