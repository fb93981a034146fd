// ---- sptShading.h: shading and gradient opacity ---------------------------
// Spliced into sptStochasticTetrahedraFS.glsl only for the SPT_SHADE and
// SPT_GRADIENT_OPACITY variants. With cell normals the cell's gradient is
// constant, so the shaded colour is the affine map sptShade.x c + sptShade.y
// (clamped at 1) of the table's colour and the gradient-opacity multiplier
// scales the cell's extinction: every pass stays exact from the tables.
// SPT_POINT_NORMALS (within SPT_SHADE, point scalars only): the normal is the
// cell's vertex gradients interpolated at a point, so the factors are set per
// point where a colour is taken (setPointShading): the particle's point, the
// coverage segment's middle, the middle of each track-length piece.
#define SPT_CELL_GRADIENT
#ifdef SPT_SHADE
uniform vec4 shading; // this volume's ambient, diffuse, specular, specular power; (1, 0, 0, 0): unshaded
#endif
#ifdef SPT_GRADIENT_OPACITY
uniform vec2 gradientOpacity[SPT_GRADIENT_OPACITY_NODES]; // (|g|, m) nodes, clamped at the ends
uniform int gradientOpacityCount;                          // 0: m = 1
#endif

// The cell's values, set once by main: (Scale, Offset) and the extinction's multiplier.
vec2 sptShade = vec2(1.0, 0.0);
float sptExtinctionScale = 1.0;

// |g| and d = |g.z| / |g| (the headlight is +z in eye axes) without overflow
// for huge gradients; a zero or non-finite gradient has no normal (d < 0).
vec2 gradientLengthAndFacing(vec3 g)
{
  float largest = max(max(abs(g.x), abs(g.y)), abs(g.z));
  if (!(largest > 0.0) || isinf(largest))
  {
    return vec2(isinf(largest) ? largest : 0.0, -1.0);
  }
  vec3 unit = g / largest;
  float scaledLength = length(unit);
  return vec2(largest * scaledLength, min(abs(unit.z) / scaledLength, 1.0));
}

#ifdef SPT_SHADE
// ComputeShadingFactors.
vec2 shadingFactors(float d)
{
  if (d < 0.0)
  {
    return vec2(shading.x + shading.y, 0.0);
  }
  float specularTerm = shading.w > 0.0 ? pow(d, shading.w) : 1.0;
  return vec2(shading.x + shading.y * d, shading.z * specularTerm);
}

vec3 shadeColor(vec3 c)
{
  return min(vec3(1.0), sptShade.x * c + sptShade.y);
}
#endif

#ifdef SPT_POINT_NORMALS
uniform samplerBuffer vertexGradients; // 4 texels per cell: vertex k's gradient (model axes)
uniform int hasVertexGradients;        // 0: this volume shades with its cells' own gradients

// The cell, its frame and the segment's ends' barycentric coordinates, set
// once by main; the vertex gradients are read only where a colour is shaded
// (not for the fragments that turn out to have no particle).
int sptCell = 0;
mat3 sptToModel = mat3(1.0);
vec4 sptWeightIn = vec4(0.0);
vec4 sptWeightOut = vec4(0.0);

void setVertexGradients(int cell, mat3 toModel, vec4 weightIn, vec4 weightOut)
{
  sptCell = cell;
  sptToModel = toModel;
  sptWeightIn = weightIn;
  sptWeightOut = weightOut;
}

// ComputePointShadingFactors: sptShade with the normal at fraction w of the
// segment (the vertex gradients interpolated linearly there, then taken to eye
// axes as setCellShading takes the cell's); the cell's own without vertex
// gradients.
void setPointShading(float w)
{
  if (hasVertexGradients != 0)
  {
    vec4 weights = mix(sptWeightIn, sptWeightOut, w);
    int texel = 4 * sptCell; // CellBuffers::VertexGradientTexelsPerCell
    vec3 g = weights.x * texelFetch(vertexGradients, texel).xyz +
      weights.y * texelFetch(vertexGradients, texel + 1).xyz +
      weights.z * texelFetch(vertexGradients, texel + 2).xyz +
      weights.w * texelFetch(vertexGradients, texel + 3).xyz;
    sptShade = shadingFactors(gradientLengthAndFacing(g * sptToModel).y);
  }
}
#endif

#ifdef SPT_GRADIENT_OPACITY
// GradientOpacityFunction::Evaluate.
float gradientOpacityMultiplier(float magnitude)
{
  if (gradientOpacityCount == 0)
  {
    return 1.0;
  }
  if (!(magnitude > gradientOpacity[0].x))
  {
    return gradientOpacity[0].y;
  }
  for (int i = 1; i < SPT_GRADIENT_OPACITY_NODES; ++i)
  {
    if (i >= gradientOpacityCount)
    {
      break;
    }
    if (magnitude < gradientOpacity[i].x)
    {
      vec2 a = gradientOpacity[i - 1];
      vec2 b = gradientOpacity[i];
      float span = b.x - a.x;
      float f = span > 0.0 ? (magnitude - a.x) / span : 1.0;
      return a.y + f * (b.y - a.y);
    }
  }
  return gradientOpacity[gradientOpacityCount - 1].y;
}
#endif

// Sets sptShade and sptExtinctionScale from the cell's gradient in model
// axes: eye axes through eyeToModel's transpose (a covector), whose lengths
// are world lengths (the camera's view is rigid).
void setCellShading(vec3 gradientModel, mat3 toModel)
{
  vec2 lf = gradientLengthAndFacing(gradientModel * toModel);
#if defined(SPT_POINT_NORMALS)
  if (hasVertexGradients == 0) // else set per point (setPointShading)
  {
    sptShade = shadingFactors(lf.y);
  }
#elif defined(SPT_SHADE)
  sptShade = shadingFactors(lf.y);
#endif
#ifdef SPT_GRADIENT_OPACITY
  sptExtinctionScale = gradientOpacityMultiplier(lf.x);
#endif
}

// A coverage-pass texel (tau_seg * colour, tau_seg) of this cell.
vec4 shadedCoverage(float tau, vec3 color)
{
  float scaled = tau * sptExtinctionScale;
#ifdef SPT_POINT_NORMALS
  setPointShading(0.5); // where the colour is taken: the segment's middle
#endif
#ifdef SPT_SHADE
  return vec4(scaled * shadeColor(color), scaled);
#else
  return vec4(scaled * color, scaled);
#endif
}

// A track-length texel (X_c, X_1) of this cell: both scale with the
// extinction, and the shaded X_c is Scale X_c + Offset X_1 (exact where the
// clamp at 1 cannot bind; else the mean colour X_c / X_1 is clamped).
vec4 shadedTrack(vec4 track)
{
  track *= sptExtinctionScale;
#ifdef SPT_SHADE
  track.rgb = min(sptShade.x * track.rgb + sptShade.y * track.a, vec3(track.a));
#endif
  return track;
}

// The track-length texel of the piece of the segment from its entry to
// fraction w of it. With point normals it is shaded here, with the normal at
// the piece's middle (one node: the shading factors' variation along the
// piece is what it leaves out); with cell normals the sum is shaded once
// (shadedTrackSum), as the clamp at 1 acts on the sum.
vec4 trackPiece(vec4 track, float w)
{
#ifdef SPT_POINT_NORMALS
  setPointShading(0.5 * w);
  return shadedTrack(track);
#else
  return track;
#endif
}

vec4 shadedTrackSum(vec4 track)
{
#ifdef SPT_POINT_NORMALS
  return track; // its pieces are shaded
#else
  return shadedTrack(track);
#endif
}
