#include "sptShaderVariant.h"

namespace spt
{
//------------------------------------------------------------------------------
std::string ShaderVariant::Defines() const
{
  std::string defines = "#define SPT_DEPTH_MODE " + std::to_string(this->DepthMode) + "\n";
  if (this->ParallelProjection)
  {
    defines += "#define SPT_PARALLEL_PROJECTION\n";
  }
  if (this->OpaqueDepth)
  {
    defines += "#define SPT_OPAQUE_DEPTH\n";
  }
  if (this->CellScalars)
  {
    defines += "#define SPT_CELL_SCALARS\n";
  }
  if (this->MultiVolume)
  {
    defines += "#define SPT_MULTI_VOLUME\n";
  }
  if (this->RasterLimit)
  {
    defines += "#define SPT_RASTER_LIMIT\n";
  }
  if (this->Stratified && !this->CoveragePass && !this->RasterLimit)
  {
    defines += "#define SPT_STRATIFIED\n";
  }
  if (this->CoveragePass)
  {
    defines += "#define SPT_COVERAGE_PASS\n";
  }
  if (this->TrackPass)
  {
    defines += "#define SPT_TRACK_PASS\n";
  }
  if (this->RandomNumbers && !this->CoveragePass && !this->TrackPass && !this->RasterLimit)
  {
    defines += "#define SPT_RANDOM_NUMBERS_OUT\n";
  }
  if (this->Shade && !this->RasterLimit)
  {
    defines += "#define SPT_SHADE\n";
    if (this->PointNormals && !this->CellScalars)
    {
      defines += "#define SPT_POINT_NORMALS\n";
    }
  }
  if (this->GradientOpacity && !this->RasterLimit)
  {
    defines += "#define SPT_GRADIENT_OPACITY\n#define SPT_GRADIENT_OPACITY_NODES " +
      std::to_string(MaximumGradientOpacityNodes) + "\n";
  }
  if (this->ClipPlanes > 0 && !this->RasterLimit)
  {
    defines += "#define SPT_CLIP_PLANES " + std::to_string(this->ClipPlanes) + "\n";
  }
  return defines;
}
}
