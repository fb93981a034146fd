// The frame's plan of the OpenGL mapper (sptFramePlan.h), decided without
// GL: the shader variant holds only what the scene uses, the ensemble is kept
// only while everything it depends on stays the same, the repetitions follow
// the time budget and the refinement's maximum, the single repetition goes
// direct only where nothing adds to it, and the ranks' agreement overrides
// the local decisions.
#include "sptFramePlan.h"

#include "vtkStochasticTetrahedraMapper.h"

#include <gtest/gtest.h>

#include <cstring>

namespace
{
using Mapper = vtkStochasticTetrahedraMapper;

spt::FrameSettings Settings()
{
  spt::FrameSettings settings;
  settings.Estimator = Mapper::StratifiedCoverage;
  settings.Seed = 7;
  settings.RepetitionCount = 8;
  settings.MaximumRepetitionCount = 20;
  return settings;
}

spt::FrameScene Scene(int inputs = 1)
{
  spt::FrameScene scene;
  for (int port = 0; port < inputs; ++port)
  {
    spt::PlannedInput input;
    input.Port = port;
    input.SelectionKey = "scalars";
    input.PropertyTime = 100 + port;
    input.CellScalars = true;
    scene.Inputs.push_back(input);
  }
  scene.DrawnCells = 1000;
  scene.CellBatches = inputs;
  scene.CameraTime = 50;
  scene.Key.Viewport[2] = scene.Key.Viewport[3] = 64;
  scene.Key.Region[2] = scene.Key.Region[3] = 64;
  return scene;
}

/// The settings of a refinement that has accumulated some repetitions.
spt::FrameSettings Refining(int accumulated)
{
  spt::FrameSettings settings = Settings();
  settings.ProgressiveRefinement = true;
  settings.AccumulatedRepetitionCount = accumulated;
  return settings;
}
}

TEST(FramePlan, VariantHoldsOnlyWhatTheSceneUses)
{
  spt::FrameScene scene = Scene();
  spt::FramePlan plan = spt::PlanFrame(Settings(), scene, spt::EnsembleKey());
  EXPECT_FALSE(plan.Variant.OpaqueDepth);
  EXPECT_TRUE(plan.Variant.CellScalars);
  EXPECT_FALSE(plan.Variant.MultiVolume);
  EXPECT_TRUE(plan.Variant.Stratified);
  EXPECT_FALSE(plan.Variant.CoveragePass); // the pass's own variant is made when it is drawn
  EXPECT_TRUE(plan.AnalyticCoverage);

  scene.OpaqueGeometry = true;
  scene.ParallelProjection = true;
  plan = spt::PlanFrame(Settings(), scene, spt::EnsembleKey());
  EXPECT_TRUE(plan.Variant.OpaqueDepth);
  EXPECT_TRUE(plan.Variant.ParallelProjection);

  // One point-scalar input: the point variant for every input.
  scene = Scene(2);
  scene.Inputs[1].CellScalars = false;
  plan = spt::PlanFrame(Settings(), scene, spt::EnsembleKey());
  EXPECT_FALSE(plan.Variant.CellScalars);
  EXPECT_TRUE(plan.Variant.MultiVolume);

  // One input in several batches, or a parallel frame: cells from an offset.
  scene = Scene();
  scene.CellBatches = 3;
  EXPECT_TRUE(spt::PlanFrame(Settings(), scene, spt::EnsembleKey()).Variant.MultiVolume);
  scene = Scene();
  scene.Parallel = true;
  EXPECT_TRUE(spt::PlanFrame(Settings(), scene, spt::EnsembleKey()).Variant.MultiVolume);
}

TEST(FramePlan, PointNormalsOnlyForAShadedInputWithVertexGradients)
{
  spt::FrameScene scene = Scene(2);
  scene.Inputs[0].CellScalars = false;
  scene.Inputs[0].PointNormals = true; // vertex gradients uploaded, but not shaded
  spt::FramePlan plan = spt::PlanFrame(Settings(), scene, spt::EnsembleKey());
  EXPECT_FALSE(plan.Variant.PointNormals);
  EXPECT_EQ(plan.Variant.Defines().find("SPT_POINT_NORMALS"), std::string::npos);

  scene.Inputs[1].Shade = true; // another input shaded (cell scalars: no vertex gradients)
  plan = spt::PlanFrame(Settings(), scene, spt::EnsembleKey());
  EXPECT_TRUE(plan.Variant.Shade);
  EXPECT_FALSE(plan.Variant.PointNormals);

  scene.Inputs[0].Shade = true;
  plan = spt::PlanFrame(Settings(), scene, spt::EnsembleKey());
  EXPECT_TRUE(plan.Variant.PointNormals);
  EXPECT_NE(plan.Variant.Defines().find("#define SPT_POINT_NORMALS\n"), std::string::npos);
  // The benchmark's raster limit shades nothing.
  spt::FrameSettings raster = Settings();
  raster.RasterLimit = true;
  plan = spt::PlanFrame(raster, scene, spt::EnsembleKey());
  EXPECT_EQ(plan.Variant.Defines().find("SPT_POINT_NORMALS"), std::string::npos);
}

TEST(FramePlan, GeneralVariantWithoutSpecialization)
{
  spt::FrameSettings settings = Settings();
  settings.ShaderVariants = false;
  const spt::FramePlan plan = spt::PlanFrame(settings, Scene(), spt::EnsembleKey());
  EXPECT_TRUE(plan.Variant.OpaqueDepth);
  EXPECT_FALSE(plan.Variant.CellScalars);
  EXPECT_TRUE(plan.Variant.MultiVolume);
}

TEST(FramePlan, EstimatorChoosesStratifiedAndCoverage)
{
  for (int e = 0; e < Mapper::NumberOfEstimators; ++e)
  {
    spt::FrameSettings settings = Settings();
    settings.Estimator = e;
    const spt::FramePlan plan = spt::PlanFrame(settings, Scene(), spt::EnsembleKey());
    EXPECT_EQ(plan.Variant.Stratified, Mapper::IsStratified(e)) << e;
    EXPECT_EQ(plan.AnalyticCoverage, Mapper::UsesAnalyticCoverage(e)) << e;
    EXPECT_EQ(plan.CoveragePass(), Mapper::UsesAnalyticCoverage(e)) << e;
    // The raster limit measures rasterization alone: no coverage pass.
    settings.RasterLimit = true;
    EXPECT_FALSE(spt::PlanFrame(settings, Scene(), spt::EnsembleKey()).CoveragePass()) << e;
  }
}

TEST(FramePlan, KeepsTheEnsembleOnlyWhileItsKeyStays)
{
  const spt::FramePlan first = spt::PlanFrame(Refining(0), Scene(), spt::EnsembleKey());
  EXPECT_FALSE(first.Keep); // nothing to keep yet
  EXPECT_TRUE(first.ClearSum());
  EXPECT_TRUE(first.CoveragePass());

  const spt::FramePlan second = spt::PlanFrame(Refining(8), Scene(), first.Key);
  EXPECT_TRUE(second.Keep);
  EXPECT_FALSE(second.ClearSum());
  EXPECT_FALSE(second.CoveragePass()); // kept with the ensemble

  // Each thing the ensemble depends on restarts it.
  auto restarts = [&](spt::FrameScene scene, spt::FrameSettings settings) {
    return !spt::PlanFrame(settings, scene, first.Key).Keep;
  };
  spt::FrameScene scene = Scene();
  scene.CameraTime = 51;
  EXPECT_TRUE(restarts(scene, Refining(8)));
  scene = Scene();
  scene.Inputs[0].PropertyTime = 999;
  EXPECT_TRUE(restarts(scene, Refining(8)));
  scene = Scene();
  scene.Inputs[0].Matrix[3] = 0.5;
  EXPECT_TRUE(restarts(scene, Refining(8)));
  scene = Scene();
  scene.Inputs[0].SelectionKey = "other";
  EXPECT_TRUE(restarts(scene, Refining(8)));
  scene = Scene();
  scene.Key.Region[2] = 32;
  EXPECT_TRUE(restarts(scene, Refining(8)));
  scene = Scene();
  scene.Key.Settings = "|surface";
  EXPECT_TRUE(restarts(scene, Refining(8)));
  scene = Scene();
  scene.Rebuilt = true;
  EXPECT_TRUE(restarts(scene, Refining(8)));
  scene = Scene();
  scene.MeanInParticles = true; // a single repetition without a sum cannot be added to
  EXPECT_TRUE(restarts(scene, Refining(8)));
  spt::FrameSettings settings = Refining(8);
  settings.Seed = 8;
  EXPECT_TRUE(restarts(Scene(), settings));
  settings = Refining(8);
  settings.Estimator = Mapper::Plain;
  EXPECT_TRUE(restarts(Scene(), settings));
  settings = Refining(8);
  settings.ProgressiveRefinement = false;
  EXPECT_TRUE(restarts(Scene(), settings));
  // The repetition counts are not in the key.
  settings = Refining(8);
  settings.RepetitionCount = 3;
  EXPECT_FALSE(restarts(Scene(), settings));
}

TEST(FramePlan, RepetitionsFollowTheBudgetAndTheMaximum)
{
  spt::FrameScene scene = Scene();
  EXPECT_EQ(spt::PlanFrame(Settings(), scene, spt::EnsembleKey()).Repetitions, 8);
  // 0.05 s allotted at 0.01 s per repetition: 5; never fewer than one.
  scene.AllocatedRenderTime = 0.05;
  scene.SecondsPerRepetition = 0.01;
  EXPECT_EQ(spt::PlanFrame(Settings(), scene, spt::EnsembleKey()).Repetitions, 5);
  scene.AllocatedRenderTime = 0.0;
  EXPECT_EQ(spt::PlanFrame(Settings(), scene, spt::EnsembleKey()).Repetitions, 1);
  scene.AllocatedRenderTime = 1.0; // more than asked for: as asked
  EXPECT_EQ(spt::PlanFrame(Settings(), scene, spt::EnsembleKey()).Repetitions, 8);

  // A kept ensemble stops at the maximum (20): 16 accumulated, 4 more, then none.
  const spt::FramePlan first = spt::PlanFrame(Refining(0), Scene(), spt::EnsembleKey());
  EXPECT_EQ(spt::PlanFrame(Refining(16), Scene(), first.Key).Repetitions, 4);
  const spt::FramePlan full = spt::PlanFrame(Refining(20), Scene(), first.Key);
  EXPECT_EQ(full.Repetitions, 0);
  EXPECT_FALSE(full.CoveragePass());
}

TEST(FramePlan, DirectOnlyForOneRepetitionThatNothingAddsTo)
{
  spt::FrameSettings settings = Settings();
  settings.RepetitionCount = 1;
  spt::FramePlan plan = spt::PlanFrame(settings, Scene(), spt::EnsembleKey());
  EXPECT_TRUE(plan.Direct);
  EXPECT_FALSE(plan.ClearSum());

  spt::FrameScene scene = Scene();
  scene.Parallel = true; // the ranks' particles meet in the sum
  EXPECT_FALSE(spt::PlanFrame(settings, scene, spt::EnsembleKey()).Direct);
  scene = Scene();
  scene.DrawnCells = 0; // nothing to draw
  EXPECT_FALSE(spt::PlanFrame(settings, scene, spt::EnsembleKey()).Anything);
  EXPECT_FALSE(spt::PlanFrame(settings, scene, spt::EnsembleKey()).Direct);
  scene.Surfaces = true; // surfaces alone are something
  EXPECT_TRUE(spt::PlanFrame(settings, scene, spt::EnsembleKey()).Direct);
  settings.DirectSingleRepetition = false;
  EXPECT_FALSE(spt::PlanFrame(settings, Scene(), spt::EnsembleKey()).Direct);
  settings = Settings();
  settings.RepetitionCount = 1;
  settings.ProgressiveRefinement = true;
  EXPECT_FALSE(spt::PlanFrame(settings, Scene(), spt::EnsembleKey()).Direct);
  settings.ProgressiveRefinement = false;
  settings.RepetitionCount = 2;
  EXPECT_FALSE(spt::PlanFrame(settings, Scene(), spt::EnsembleKey()).Direct);
}

TEST(FramePlan, TrackLengthIsAnalyticCoverageAndNeverDirect)
{
  spt::FrameSettings settings = Settings();
  settings.Estimator = vtkStochasticTetrahedraMapper::TrackLength;
  settings.RepetitionCount = 1;
  spt::FramePlan plan = spt::PlanFrame(settings, Scene(), spt::EnsembleKey());
  EXPECT_TRUE(plan.TrackLength && plan.AnalyticCoverage && plan.Variant.Stratified);
  EXPECT_FALSE(plan.Direct); // its tracks go to the sum even at LR 1
  spt::FrameScene scene = Scene();
  scene.Parallel = true; // composited across ranks too (sptDistributedEnsemble.h)
  plan = spt::PlanFrame(settings, scene, spt::EnsembleKey());
  EXPECT_TRUE(plan.TrackLength && plan.AnalyticCoverage);
  EXPECT_FALSE(plan.Direct);
  settings.RasterLimit = true;
  EXPECT_FALSE(spt::PlanFrame(settings, Scene(), spt::EnsembleKey()).TrackLength);
  settings = Settings();
  settings.Estimator = vtkStochasticTetrahedraMapper::StratifiedCoverage;
  EXPECT_FALSE(spt::PlanFrame(settings, Scene(), spt::EnsembleKey()).TrackLength);
}

TEST(FramePlan, AgreementOverridesTheLocalPlan)
{
  const spt::FramePlan first = spt::PlanFrame(Refining(0), Scene(), spt::EnsembleKey());
  spt::FramePlan plan = spt::PlanFrame(Refining(8), Scene(), first.Key);
  ASSERT_TRUE(plan.Keep);
  spt::FrameAgreement agreement;
  agreement.Agreed = true;
  agreement.Keep = true;
  agreement.Repetitions = 3; // another rank affords fewer
  spt::ApplyAgreement(plan, agreement, 8);
  EXPECT_TRUE(plan.Keep);
  EXPECT_EQ(plan.Repetitions, 3);

  // Another rank restarts: this one restarts too, with at most RepetitionCount.
  plan = spt::PlanFrame(Refining(8), Scene(), first.Key);
  agreement.Keep = false;
  agreement.Repetitions = 12;
  spt::ApplyAgreement(plan, agreement, 8);
  EXPECT_FALSE(plan.Keep);
  EXPECT_EQ(plan.Repetitions, 8);
  EXPECT_TRUE(plan.CoveragePass());
  EXPECT_TRUE(plan.ClearSum());
}

TEST(FramePlan, TermsAndBatches)
{
  spt::FramePlan plan = spt::PlanFrame(Settings(), Scene(), spt::EnsembleKey());
  const double clipping[2] = { 0.5, 20.0 };
  spt::FrameTerms terms = spt::MakeFrameTerms(plan, Settings(), 1000, 64, 48, 2, clipping);
  EXPECT_EQ(terms.Failed, 0);
  EXPECT_EQ(terms.Width, 64);
  EXPECT_EQ(terms.Height, 48);
  EXPECT_EQ(terms.Seed, 7);
  EXPECT_EQ(terms.Estimator, Mapper::StratifiedCoverage);
  EXPECT_EQ(terms.Compositing, 2);
  EXPECT_EQ(terms.Repetitions, 8);
  EXPECT_EQ(terms.Keep, 0);
  EXPECT_EQ(terms.Accumulated, 0);
  EXPECT_EQ(terms.Region[2], 64);
  EXPECT_EQ(terms.DrawnCells, 1000);
  double near = 0.0, far = 0.0;
  std::memcpy(&near, &terms.NearBits, sizeof(near));
  std::memcpy(&far, &terms.FarBits, sizeof(far));
  EXPECT_EQ(near, 0.5);
  EXPECT_EQ(far, 20.0);

  EXPECT_EQ(spt::CompositingBatch(false, 16, 4096), 1);
  EXPECT_EQ(spt::CompositingBatch(true, 16, 4096), 16);
  // 24 bytes per pixel and repetition within 256 MiB: 2^28 / (24 * 2^20) = 10.
  EXPECT_EQ(spt::CompositingBatch(true, 16, 1 << 20), 10);
  EXPECT_EQ(spt::CompositingBatch(true, 16, 1 << 30), 1);
}
