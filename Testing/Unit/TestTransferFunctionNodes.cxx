// VTK's transfer functions as the renderers read them (sptTransferFunctionNodes.h):
// colour spaces, midpoints and sharpness sampled as VTK evaluates them, within
// 1/1024, and linear functions kept node for node.
#include "sptOpticalModel.h"
#include "sptTransferFunction.h"
#include "sptTransferFunctionNodes.h"
#include "sptTransferFunctionTable.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
constexpr double Tolerance = 1.0 / 1024.0;

/// ParaView's default colour map "Cool to Warm" (its presets' RGB points,
/// Diverging), over [low, high].
void CoolToWarm(vtkColorTransferFunction* color, double low, double high)
{
  color->RemoveAllPoints();
  color->SetColorSpaceToDiverging();
  const double points[3][4] = { { 0.0, 0.23137254902, 0.298039215686, 0.752941176471 },
    { 0.5, 0.865, 0.865, 0.865 }, { 1.0, 0.705882352941, 0.0156862745098, 0.149019607843 } };
  for (const auto& p : points)
  {
    color->AddRGBPoint(low + p[0] * (high - low), p[1], p[2], p[3]);
  }
}

/// Opacity with a step (sharpness 1), a sharp curve with an off-centre
/// midpoint, and plain linear pieces.
void SharpOpacity(vtkPiecewiseFunction* opacity)
{
  opacity->RemoveAllPoints();
  opacity->AddPoint(-1.0, 0.0);
  opacity->AddPoint(0.2, 0.05, 0.5, 1.0);  // [0.2, 1.1]: a step at its middle
  opacity->AddPoint(1.1, 0.7, 0.3, 0.75);  // [1.1, 2.0]: sharp, midpoint 0.3
  opacity->AddPoint(2.0, 0.95);
  opacity->AddPoint(3.0, 0.2);
}

double ClampedOpacity(double a)
{
  return std::min(std::max(a, 0.0), spt::MaximumUnitOpacity);
}

struct Errors
{
  double Color = 0.0, Opacity = 0.0, Extinction = 0.0;
};

/// tf against VTK's own evaluation at n scalars over [low, high].
Errors CompareWithVTK(const spt::TransferFunction& tf, vtkColorTransferFunction* color,
  vtkPiecewiseFunction* opacity, double low, double high, int n = 10000)
{
  Errors e;
  for (int i = 0; i < n; ++i)
  {
    const double s = low + (high - low) * (i + 0.5) / n;
    double rgb[3];
    color->GetColor(s, rgb);
    const auto ours = tf.ColorAt(s);
    for (int c = 0; c < 3; ++c)
    {
      e.Color = std::max(e.Color, std::abs(ours[c] - rgb[c]));
    }
    const double a = ClampedOpacity(opacity->GetValue(s));
    e.Opacity = std::max(e.Opacity, std::abs(tf.Opacity(s) - a));
    e.Extinction = std::max(e.Extinction,
      std::abs(tf.Extinction(s) * tf.GetUnitDistance() + std::log1p(-a)));
  }
  return e;
}
}

TEST(TransferFunctionNodes, CoolToWarmAndASharpOpacityAreVTKsAt10000Scalars)
{
  vtkNew<vtkColorTransferFunction> color;
  CoolToWarm(color, -0.5, 2.5);
  vtkNew<vtkPiecewiseFunction> opacity;
  SharpOpacity(opacity);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  spt::TransferFunction tf;
  std::string error, warning;
  ASSERT_TRUE(tf.Build(property, error, warning)) << error;
  EXPECT_TRUE(warning.empty()) << warning;
  // Beyond the nodes on both sides (clamping: the end values).
  const Errors e = CompareWithVTK(tf, color, opacity, -2.0, 4.0);
  std::printf("sampled: colour %.3g, opacity %.3g, extinction %.3g; %zu breakpoints\n", e.Color,
    e.Opacity, e.Extinction, tf.Breakpoints().size());
  EXPECT_LT(e.Color, Tolerance);
  EXPECT_LT(e.Opacity, Tolerance);
  EXPECT_LT(e.Extinction, Tolerance);
  spt::NodeReading colorReading, opacityReading;
  spt::ReadColorNodes(color, colorReading);
  spt::ReadPiecewiseNodes(opacity, true, opacityReading);
  std::printf("nodes: colour %zu (deviation %.3g), opacity %zu (%.3g)\n", colorReading.Nodes,
    colorReading.LargestDeviation, opacityReading.Nodes, opacityReading.LargestDeviation);
  EXPECT_TRUE(colorReading.Sampled && opacityReading.Sampled);
  EXPECT_LT(colorReading.Nodes, 200u); // a few dozen per interval of a smooth map

  // Negative control: the same nodes read as linear in RGB (the reading
  // before sampling) miss both bounds by far.
  std::vector<std::array<double, 2>> opacityNodes;
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    double node[4];
    opacity->GetNodeValue(i, node);
    opacityNodes.push_back({ node[0], node[1] });
  }
  std::vector<std::array<double, 4>> colorNodes;
  for (int i = 0; i < color->GetSize(); ++i)
  {
    double node[6];
    color->GetNodeValue(i, node);
    colorNodes.push_back({ node[0], node[1], node[2], node[3] });
  }
  spt::TransferFunction linear;
  ASSERT_TRUE(linear.Build(opacityNodes, colorNodes, 1.0, true, error)) << error;
  const Errors old = CompareWithVTK(linear, color, opacity, -2.0, 4.0);
  std::printf("read as linear: colour %.3g, opacity %.3g\n", old.Color, old.Opacity);
  EXPECT_GT(old.Color, 20 * Tolerance);
  EXPECT_GT(old.Opacity, 100 * Tolerance);
}

TEST(TransferFunctionNodes, TheMappersTableIsVTKsFunction)
{
  // What the OpenGL mapper samples: the table (4096 entries over the data's
  // range) interpolated between entries. Its colour is within the bound of
  // VTK's at 10,000 scalars; its S is exact at the entries for the sampled
  // extinction, which is within 1/1024 per unit distance of VTK's, so S
  // is within 1/1024 x (s - min) / u of VTK's integral.
  vtkNew<vtkColorTransferFunction> color;
  CoolToWarm(color, 0.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.1);
  opacity->AddPoint(0.4, 0.1, 0.5, 1.0); // a step at 0.7
  opacity->AddPoint(1.0, 0.8);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.5);
  spt::TransferFunction tf;
  std::string error, warning;
  ASSERT_TRUE(tf.Build(property, error, warning)) << error;
  const spt::TransferFunctionTable table = spt::BuildTransferFunctionTable(tf, 0.0, 1.0, 4096);
  double colorError = 0.0;
  for (int i = 0; i < 10000; ++i)
  {
    const double s = (i + 0.5) / 10000;
    const double x = s * (table.Size - 1);
    const int j = std::min(static_cast<int>(x), table.Size - 2);
    const double w = x - j;
    double rgb[3];
    color->GetColor(s, rgb);
    for (int c = 0; c < 3; ++c)
    {
      const double ours =
        (1 - w) * table.Color[4 * j + c] + w * table.Color[4 * (j + 1) + c];
      colorError = std::max(colorError, std::abs(ours - rgb[c]));
    }
  }
  EXPECT_LT(colorError, Tolerance);
  // VTK's S by the midpoint rule on a fine grid (a step costs it one cell's error).
  const int fine = 400000;
  double vtkS = 0.0, worst = 0.0;
  int entry = 1;
  for (int k = 0; k < fine && entry < table.Size; ++k)
  {
    const double s0 = double(k) / fine, s1 = double(k + 1) / fine;
    vtkS += (s1 - s0) * -std::log1p(-ClampedOpacity(opacity->GetValue(0.5 * (s0 + s1)))) / 0.5;
    if (std::abs(s1 - table.ScalarAt(entry)) < 0.5 / fine)
    {
      const double ours = spt::TableCumulative(table, table.ScalarAt(entry));
      const double bound = Tolerance * table.ScalarAt(entry) / 0.5 + 1e-5;
      worst = std::max(worst, std::abs(ours - vtkS) / bound);
      ++entry;
    }
  }
  std::printf("table colour error %.3g, S error / bound %.3g\n", colorError, worst);
  EXPECT_GT(entry, 4000);
  EXPECT_LT(worst, 1.0);
}

TEST(TransferFunctionNodes, LinearFunctionsKeepTheirNodes)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 0.0, 0.0);
  color->AddRGBPoint(0.3, 0.2, 0.4, 0.9, 0.5, 0.005); // VTK's linear: sharpness < 0.01
  color->AddRGBPoint(1.0, 0.0, 0.0, 1.0, 0.2, 0.9);  // the last node's shape describes nothing
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.6, 0.5);
  opacity->AddPoint(1.0, 0.1, 0.7, 0.3);
  spt::NodeReading reading;
  const auto colorNodes = spt::ReadColorNodes(color, reading);
  EXPECT_FALSE(reading.Sampled);
  ASSERT_EQ(colorNodes.size(), 3u);
  EXPECT_EQ(colorNodes[1][0], 0.3);
  EXPECT_EQ(colorNodes[1][3], 0.9);
  const auto opacityNodes = spt::ReadPiecewiseNodes(opacity, true, reading);
  EXPECT_FALSE(reading.Sampled);
  ASSERT_EQ(opacityNodes.size(), 3u);
  EXPECT_EQ(opacityNodes[2][1], 0.1);
  // A midpoint, a colour space or a log scale each makes it sampled.
  color->SetColorSpaceToLab();
  EXPECT_FALSE(spt::IsLinearBetweenNodes(color));
  color->SetColorSpaceToRGB();
  color->SetScaleToLog10();
  EXPECT_FALSE(spt::IsLinearBetweenNodes(color));
  color->SetScaleToLinear();
  EXPECT_TRUE(spt::IsLinearBetweenNodes(color));
  opacity->AddPoint(0.6, 0.5, 0.4, 0.0);
  EXPECT_FALSE(spt::IsLinearBetweenNodes(opacity));
}

TEST(TransferFunctionNodes, EveryColourSpaceAndScaleIsWithinTheBound)
{
  // HSV with and without wrapping (the hue from red to magenta goes the short
  // way round with it), Lab, Step, Diverging, a log scale, a midpoint and a
  // sharp node: each within 1/1024 of GetColor at 10,000 scalars.
  struct Case
  {
    const char* Name;
    int Space;
    bool Wrap;
    bool Log;
  };
  const Case cases[] = { { "HSV wrapped", VTK_CTF_HSV, true, false },
    { "HSV", VTK_CTF_HSV, false, false }, { "Lab", VTK_CTF_LAB, true, false },
    { "Step", VTK_CTF_STEP, true, false }, { "Diverging", VTK_CTF_DIVERGING, true, false },
    { "RGB log10", VTK_CTF_RGB, true, true }, { "Lab log10", VTK_CTF_LAB, true, true } };
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.5);
  for (const Case& c : cases)
  {
    vtkNew<vtkColorTransferFunction> color;
    color->SetColorSpace(c.Space);
    color->SetHSVWrap(c.Wrap);
    color->AddRGBPoint(0.1, 1.0, 0.0, 0.0);
    color->AddRGBPoint(0.5, 1.0, 0.0, 0.8, 0.3, 0.0);
    color->AddRGBPoint(1.0, 0.1, 0.9, 0.2, 0.5, 1.0);
    color->AddRGBPoint(2.0, 0.9, 0.9, 0.1, 0.6, 0.5);
    color->AddRGBPoint(3.0, 0.0, 0.2, 0.5);
    if (c.Log)
    {
      color->SetScaleToLog10();
    }
    vtkNew<vtkVolumeProperty> property;
    property->SetColor(color);
    property->SetScalarOpacity(opacity);
    spt::TransferFunction tf;
    std::string error, warning;
    ASSERT_TRUE(tf.Build(property, error, warning)) << error;
    EXPECT_TRUE(warning.empty()) << c.Name << ": " << warning;
    const Errors e = CompareWithVTK(tf, color, opacity, 0.0, 3.5);
    std::printf("%s: colour %.3g with %zu breakpoints\n", c.Name, e.Color, tf.Breakpoints().size());
    EXPECT_LT(e.Color, Tolerance) << c.Name;
  }
}

TEST(TransferFunctionNodes, ClampingAndRangeColoursOutsideTheNodes)
{
  vtkNew<vtkColorTransferFunction> color;
  CoolToWarm(color, 1.0, 2.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(1.0, 0.3);
  opacity->AddPoint(2.0, 0.6, 0.2, 0.4);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  for (int mode = 0; mode < 3; ++mode)
  {
    color->SetClamping(mode != 0);
    opacity->SetClamping(mode != 0);
    color->SetUseBelowRangeColor(mode == 2);
    color->SetUseAboveRangeColor(mode == 2);
    color->SetBelowRangeColor(0.0, 1.0, 0.0);
    color->SetAboveRangeColor(1.0, 0.0, 1.0);
    spt::TransferFunction tf;
    std::string error, warning;
    ASSERT_TRUE(tf.Build(property, error, warning)) << error;
    const Errors e = CompareWithVTK(tf, color, opacity, 0.0, 3.0);
    EXPECT_LT(e.Color, Tolerance) << "mode " << mode;
    EXPECT_LT(e.Extinction, Tolerance) << "mode " << mode;
    double rgb[3];
    color->GetColor(2.0, rgb); // the last node itself keeps its colour
    EXPECT_NEAR(tf.ColorAt(2.0)[1], rgb[1], 1e-12) << "mode " << mode;
  }
}

TEST(TransferFunctionNodes, CIEDE2000IsReadFromOneTable)
{
  // VTK builds a helper path on each GetTable call in this colour space
  // (about 0.1 s): the reading takes one dense table, not one call per
  // scalar. VTK rounds these colours to 8 bits, a staircase that no line
  // follows closer than half a step: the bound is one step, 1/255. Compared
  // with one GetTable call of 10,000 entries.
  vtkNew<vtkColorTransferFunction> color;
  color->SetColorSpaceToLabCIEDE2000();
  color->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
  color->AddRGBPoint(1.0, 0.9, 0.9, 0.2, 0.3, 0.4);
  color->AddRGBPoint(2.0, 0.8, 0.1, 0.1, 0.5, 1.0);
  color->AddRGBPoint(3.0, 0.2, 0.8, 0.3);
  spt::NodeReading reading;
  const auto nodes = spt::ReadColorNodes(color, reading);
  ASSERT_TRUE(reading.Sampled);
  std::vector<double> table(3 * 10000);
  color->GetTable(0.0, 3.0, 10000, table.data());
  double largest = 0.0;
  for (int i = 0; i < 10000; ++i)
  {
    const double s = 3.0 * i / 9999.0;
    const auto upper = std::upper_bound(nodes.begin(), nodes.end(), s,
      [](double x, const std::array<double, 4>& node) { return x < node[0]; });
    ASSERT_TRUE(upper != nodes.begin());
    const auto& n0 = *(upper - 1);
    const auto& n1 = upper == nodes.end() ? n0 : *upper;
    const double w = n1[0] > n0[0] ? (s - n0[0]) / (n1[0] - n0[0]) : 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double ours = n0[c + 1] + w * (n1[c + 1] - n0[c + 1]);
      largest = std::max(largest, std::abs(ours - table[3 * i + c]));
    }
  }
  std::printf("CIEDE2000: colour %.3g with %zu nodes\n", largest, nodes.size());
  EXPECT_LT(largest, 1.0 / 255.0);
  EXPECT_LT(nodes.size(), 400u);
  // The step (sharpness 1 on [2, 3]) at VTK's switch, to the double.
  double below[3], above[3];
  color->GetColor(2.5, above);
  color->GetColor(std::nextafter(2.5, 0.0), below);
  EXPECT_EQ(below[0], 0.8);
  EXPECT_EQ(above[0], 0.2);
  const bool hasSwitch = std::any_of(nodes.begin(), nodes.end(),
    [](const std::array<double, 4>& n) { return n[0] == 2.5 && n[1] == 0.2; });
  EXPECT_TRUE(hasSwitch);
}

TEST(TransferFunctionNodes, NonFiniteNodesAreRefusedNotSampled)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.1, 0.3, 0.5);
  opacity->AddPoint(1.0, std::nan(""));
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  spt::TransferFunction tf;
  std::string error, warning;
  EXPECT_FALSE(tf.Build(property, error, warning));
  EXPECT_NE(error.find("finite"), std::string::npos) << error;
}
