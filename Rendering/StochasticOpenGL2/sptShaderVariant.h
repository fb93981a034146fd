/**
 * @file sptShaderVariant.h
 * @brief Which features of the stochastic tetrahedra shader a scene needs,
 *        and the #defines that compile only those.
 *
 * The mapper compiles one variant of sptStochasticTetrahedraFS.glsl per
 * combination in use, so a scene pays for no uniform, texture or branch it
 * does not need: the depth rule and the projection; the opaque
 * scene's depth only when the renderer has opaque geometry; the per-vertex
 * interpolation and table inversion only for point scalars; the per-volume
 * random-number offset only for several volumes (or one volume uploaded in
 * several batches); the stratified numbers only for the estimators that use
 * them. The analytic-coverage pass is a variant of the same shader (the same
 * segment, no random number, no particle).
 */
#ifndef sptShaderVariant_h
#define sptShaderVariant_h

#include <string>


namespace spt
{
struct ShaderVariant
{
  int DepthMode = 0;               ///< vtkStochasticTetrahedraMapper::DepthModes
  bool ParallelProjection = false; ///< the camera's projection
  bool OpaqueDepth = true;         ///< segments end at the opaque scene's depth
  bool CellScalars = false;        ///< every drawn input has one scalar per cell
  bool MultiVolume = false;        ///< several inputs or batches: cells numbered from an offset
  bool RasterLimit = false;        ///< the benchmark's trivial fragment shader
  bool Stratified = false;         ///< stratified numbers over the repetitions (the estimator)
  bool CoveragePass = false;       ///< the analytic-coverage pass: optical depth sums, no particles
  bool TrackPass = false;          ///< the track-length pass: (c sigma, sigma) up to the particle
  bool RandomNumbers = false;      ///< tests: the particle pass writes its random numbers
  bool Shade = false;              ///< some volume is shaded (sptShadingFS.glsl)
  bool GradientOpacity = false;    ///< some volume scales its extinction by the gradient
  bool PointNormals = false;       ///< some shaded volume has point normals (vertex gradients)

  /// Gradient-opacity nodes a volume may have (the shader's uniform array).
  static constexpr int MaximumGradientOpacityNodes = 32;
  int ClipPlanes = 0;              ///< the mapper's clipping planes (0: none, no clipping code)

  /// The #define lines this variant injects at the shader's //SPT::Defines.
  std::string Defines() const;
};
}

#endif
