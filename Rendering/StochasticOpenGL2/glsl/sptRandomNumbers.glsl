// The counter-based random numbers of Module/sptRandom.h, line for line,
// with the same names; shared by the stochastic tetrahedra and the
// translucent surface shaders (the mapper splices this file in at their
// //SPT::Random). The stratified numbers only with SPT_STRATIFIED.

uvec4 hashPCG4D(uvec4 v)
{
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.w;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v.w += v.y * v.z;
  v ^= v >> 16u;
  v.x += v.y * v.w;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v.w += v.y * v.z;
  return v;
}

float uniformFromHash(uint word)
{
  return float(word >> 8u) * (1.0 / 16777216.0);
}

float fragmentUniform(uint pixelX, uint pixelY, uint cell, uint rep, uint seedValue)
{
  return uniformFromHash(hashPCG4D(uvec4(pixelX, pixelY, cell, rep ^ (seedValue * 0x9E3779B9u))).x);
}

#ifdef SPT_STRATIFIED
uint reverseBits(uint x)
{
  x = ((x >> 1u) & 0x55555555u) | ((x & 0x55555555u) << 1u);
  x = ((x >> 2u) & 0x33333333u) | ((x & 0x33333333u) << 2u);
  x = ((x >> 4u) & 0x0F0F0F0Fu) | ((x & 0x0F0F0F0Fu) << 4u);
  x = ((x >> 8u) & 0x00FF00FFu) | ((x & 0x00FF00FFu) << 8u);
  return (x >> 16u) | (x << 16u);
}

uint hashLowBias(uint x)
{
  x ^= x >> 16u;
  x *= 0x7feb352du;
  x ^= x >> 15u;
  x *= 0x846ca68bu;
  x ^= x >> 16u;
  return x;
}

const int StratifiedLevels = 12;

uint shuffleRepetition(uint rep, uint key)
{
  uint result = rep;
  for (int level = 0; level < StratifiedLevels; ++level)
  {
    uint above = rep >> uint(level + 1);
    uint node = (above << 4u) | uint(level);
    result ^= (hashLowBias(node ^ key) >> 31u) << uint(level);
  }
  return result;
}

uint stratifiedPoint(uint rep, uint shuffleKey, uint shift)
{
  return reverseBits(shuffleRepetition(rep, shuffleKey)) ^ shift;
}

float stratifiedUniform(uint pixelX, uint pixelY, uint cell, uint rep, uint seedValue)
{
  uvec4 keys = hashPCG4D(uvec4(pixelX, pixelY, cell, (seedValue * 0x9E3779B9u) ^ 0x5bd1e995u));
  return uniformFromHash(stratifiedPoint(rep, keys.x, keys.y));
}
#endif

// Surface triangles' numbers: a stream apart from every cell's (sptRandom.h,
// surfaceStream: the top bit of the cell word, and a seed word of their own).
const uint SurfaceStreamBit = 0x80000000u;
const uint SurfaceSeedKey = 0x2545F491u;

uint surfaceStream(uint triangle)
{
  return SurfaceStreamBit | triangle;
}

float surfaceFragmentUniform(uint pixelX, uint pixelY, uint triangle, uint rep, uint seedValue)
{
  return fragmentUniform(pixelX, pixelY, surfaceStream(triangle), rep, seedValue ^ SurfaceSeedKey);
}

#ifdef SPT_STRATIFIED
float surfaceStratifiedUniform(uint pixelX, uint pixelY, uint triangle, uint rep, uint seedValue)
{
  return stratifiedUniform(pixelX, pixelY, surfaceStream(triangle), rep, seedValue ^ SurfaceSeedKey);
}
#endif
