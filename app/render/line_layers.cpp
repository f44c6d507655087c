#include "render/line_layers.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

namespace agrimap::render {
namespace {

vtkSmartPointer<vtkActor> line_actor(vtkPoints* points, vtkCellArray* lines, const double rgb[3],
                                     float width_px) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->GetProperty()->SetLineWidth(width_px);
  actor->GetProperty()->LightingOff();
  return actor;
}

}  // namespace

PolylineLayer::PolylineLayer(const std::vector<Eigen::Vector3d>& points, const double rgb[3],
                             float width_px) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();  // map coordinates can be large (UTM); keep full precision
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  if (points.size() >= 2) {
    lines->InsertNextCell(static_cast<vtkIdType>(points.size()));
    for (const auto& p : points) lines->InsertCellPoint(pts->InsertNextPoint(p.x(), p.y(), p.z()));
    empty_ = false;
  }
  actors_ = {line_actor(pts, lines, rgb, width_px)};
}

bool PolylineLayer::bounds(double out[6]) const {
  if (empty_) return false;
  actors_.front()->GetMapper()->GetInput()->GetBounds(out);
  return true;
}

BoxLayer::BoxLayer(const Roi& roi, const double rgb[3], float width_px) : roi_(roi) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  // Corner i has x from bit 0, y from bit 1, z from bit 2.
  for (int i = 0; i < 8; ++i) {
    pts->InsertNextPoint(i & 1 ? roi.max_x : roi.min_x, i & 2 ? roi.max_y : roi.min_y,
                         i & 4 ? roi.max_z : roi.min_z);
  }
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (i & bit) continue;  // each edge once: from the corner with the bit cleared
      const vtkIdType edge[2] = {i, i | bit};
      lines->InsertNextCell(2, edge);
    }
  }
  actors_ = {line_actor(pts, lines, rgb, width_px)};
}

bool BoxLayer::bounds(double out[6]) const {
  const double b[6] = {roi_.min_x, roi_.max_x, roi_.min_y, roi_.max_y, roi_.min_z, roi_.max_z};
  for (int i = 0; i < 6; ++i) out[i] = b[i];
  return true;
}

}  // namespace agrimap::render
