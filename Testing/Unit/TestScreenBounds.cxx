// Unit tests of sptScreenBounds.h: the screen rectangle of a box for known
// cameras, against pixel coordinates worked out by hand.
#include "sptScreenBounds.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

namespace
{
/// projection * view of camera at aspect width / height.
void WorldToClip(vtkCamera* camera, int width, int height, double matrix[16])
{
  vtkNew<vtkMatrix4x4> clip;
  vtkMatrix4x4::Multiply4x4(
    camera->GetProjectionTransformMatrix(double(width) / height, -1.0, 1.0),
    camera->GetViewTransformMatrix(), clip);
  std::copy(clip->GetData(), clip->GetData() + 16, matrix);
}

spt::PixelRectangle Rectangle(int x0, int y0, int x1, int y1)
{
  spt::PixelRectangle r;
  r.X0 = x0;
  r.Y0 = y0;
  r.X1 = x1;
  r.Y1 = y1;
  return r;
}
}

TEST(ScreenBounds, ParallelProjectionOfACentredBox)
{
  // Parallel scale 2: the viewport shows [-2, 2] vertically and horizontally
  // (square). The box [-1, 1] x [-0.5, 0.5] covers the middle half
  // horizontally and the middle quarter vertically: pixels [50, 150) x [75,
  // 125) of 200 x 200, grown by one.
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.0, 0.0, 10.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(2.0);
  camera->SetClippingRange(1.0, 100.0);
  double matrix[16];
  WorldToClip(camera, 200, 200, matrix);
  const double bounds[6] = { -1.0, 1.0, -0.5, 0.5, -1.0, 1.0 };
  EXPECT_EQ(spt::ScreenRectangle(bounds, matrix, 200, 200), Rectangle(49, 74, 151, 126));
}

TEST(ScreenBounds, PerspectiveUsesTheNearestCorners)
{
  // View angle 90 degrees: at distance d the viewport's half-height is d.
  // The box's near face (z = 1) is at distance 9 and reaches x = 1, so its
  // corners project to 1/9 of the half-width: 90 +- 10 pixels of 180.
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.0, 0.0, 10.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewAngle(90.0);
  camera->SetClippingRange(1.0, 100.0);
  double matrix[16];
  WorldToClip(camera, 180, 180, matrix);
  const double bounds[6] = { -1.0, 1.0, -1.0, 1.0, -1.0, 1.0 };
  EXPECT_EQ(spt::ScreenRectangle(bounds, matrix, 180, 180), Rectangle(79, 79, 101, 101));
  // A box at x in [8, 10]: its leftmost corner is x = 8 on the far face
  // (distance 11), at 8/11 of the half-width, pixel 90 + 90 * 8/11 = 155.45;
  // its near face reaches 10/9, past the edge: clamped to the viewport.
  const double right[6] = { 8.0, 10.0, -1.0, 1.0, -1.0, 1.0 };
  EXPECT_EQ(spt::ScreenRectangle(right, matrix, 180, 180), Rectangle(154, 79, 180, 101));
}

TEST(ScreenBounds, WholeViewportWhenTheBoxCrossesTheNearPlane)
{
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.0, 0.0, 10.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetClippingRange(1.0, 100.0);
  double matrix[16];
  WorldToClip(camera, 64, 48, matrix);
  const double around[6] = { -1.0, 1.0, -1.0, 1.0, 5.0, 9.5 }; // z = 9.5 is before the near plane
  EXPECT_EQ(spt::ScreenRectangle(around, matrix, 64, 48), Rectangle(0, 0, 64, 48));
  const double behind[6] = { -1.0, 1.0, -1.0, 1.0, 11.0, 12.0 }; // behind the camera
  EXPECT_EQ(spt::ScreenRectangle(behind, matrix, 64, 48), Rectangle(0, 0, 64, 48));
}

TEST(ScreenBounds, EmptyOutsideTheViewport)
{
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.0, 0.0, 10.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewAngle(90.0);
  camera->SetClippingRange(1.0, 100.0);
  double matrix[16];
  WorldToClip(camera, 100, 100, matrix);
  const double aside[6] = { 50.0, 60.0, -1.0, 1.0, -1.0, 1.0 }; // far to the right
  EXPECT_TRUE(spt::ScreenRectangle(aside, matrix, 100, 100).IsEmpty());
  // The union keeps the other one.
  const double centre[6] = { -1.0, 1.0, -1.0, 1.0, -1.0, 1.0 };
  const spt::PixelRectangle inside = spt::ScreenRectangle(centre, matrix, 100, 100);
  EXPECT_EQ(spt::Union(spt::ScreenRectangle(aside, matrix, 100, 100), inside), inside);
  EXPECT_EQ(spt::Union(inside, Rectangle(0, 0, 10, 10)), Rectangle(0, 0, inside.X1, inside.Y1));
}
