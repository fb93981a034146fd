// The shaders' random numbers (glsl/sptRandomNumbers.glsl, the snippet the
// mapper splices into its fragment shaders) equal Module/sptRandom.h's bit for
// bit: a full-screen quad evaluates the four functions for every pixel of a
// tiny float framebuffer (a cell, repetition and seed per pixel that use
// every bit), read back and compared with the C++ ones as float bits.
// The comparison can fail: the same C++ numbers with another seed must
// differ on almost every pixel (a read-back of zeros or constants fails too).
//   TestShaderRandomNumbers PATH/sptRandomNumbers.glsl
#include "sptRandom.h"
#include "sptTestSupport.h"

#include "vtkNew.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr int Width = 64;
constexpr int Height = 32;
constexpr std::uint32_t Seed = 0xDEADBEEFu;

// The per-pixel inputs, the same in GLSL (below) and C++.
std::uint32_t CellOf(std::uint32_t x, std::uint32_t y)
{
  return x * 2654435761u + y * 40503u;
}
std::uint32_t RepetitionOf(std::uint32_t x, std::uint32_t y)
{
  return (x ^ (y * 37u)) & 4095u;
}
std::uint32_t SeedOf(std::uint32_t x, std::uint32_t y)
{
  return Seed + x * 977u + y;
}

std::uint32_t Bits(float value)
{
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

std::vector<float> Expected(std::uint32_t seedOffset)
{
  std::vector<float> out(4 * Width * Height);
  for (std::uint32_t y = 0; y < std::uint32_t(Height); ++y)
  {
    for (std::uint32_t x = 0; x < std::uint32_t(Width); ++x)
    {
      const std::uint32_t cell = CellOf(x, y), rep = RepetitionOf(x, y);
      const std::uint32_t seed = SeedOf(x, y) + seedOffset;
      float* p = &out[4 * (y * Width + x)];
      p[0] = spt::fragmentUniform(x, y, cell, rep, seed);
      p[1] = spt::stratifiedUniform(x, y, cell, rep, seed);
      p[2] = spt::surfaceFragmentUniform(x, y, cell & 0x7FFFFFFFu, rep, seed);
      p[3] = spt::surfaceStratifiedUniform(x, y, cell & 0x7FFFFFFFu, rep, seed);
    }
  }
  return out;
}
}

int TestShaderRandomNumbers(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "ERROR: usage: TestShaderRandomNumbers PATH/sptRandomNumbers.glsl\n";
    return EXIT_FAILURE;
  }
  std::ifstream file(argv[1]);
  if (!file)
  {
    std::cerr << "ERROR: cannot read " << argv[1] << "\n";
    return EXIT_FAILURE;
  }
  std::stringstream snippet;
  snippet << file.rdbuf();
  char constants[256];
  std::snprintf(constants, sizeof constants, "const uint SeedBase = %uu;\n", Seed);
  const std::string fragment = std::string("//VTK::System::Dec\n//VTK::Output::Dec\n") +
    "in vec2 texCoord;\n#define SPT_STRATIFIED\n" + snippet.str() + constants +
    R"(
void main()
{
  if (texCoord.x < -1.0)
  {
    discard; // never: it keeps the quad's texture coordinate attribute alive
  }
  uint x = uint(gl_FragCoord.x);
  uint y = uint(gl_FragCoord.y);
  uint cell = x * 2654435761u + y * 40503u;
  uint rep = (x ^ (y * 37u)) & 4095u;
  uint seedValue = SeedBase + x * 977u + y;
  gl_FragData[0] = vec4(fragmentUniform(x, y, cell, rep, seedValue),
    stratifiedUniform(x, y, cell, rep, seedValue),
    surfaceFragmentUniform(x, y, cell & 0x7FFFFFFFu, rep, seedValue),
    surfaceStratifiedUniform(x, y, cell & 0x7FFFFFFFu, rep, seedValue));
}
)";

  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  if (!window)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  window->SetSize(Width, Height);
  window->Render();
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!gl)
  {
    std::cerr << "ERROR: not an OpenGL window\n";
    return EXIT_FAILURE;
  }
  gl->MakeCurrent();

  std::vector<float> pixels(4 * Width * Height, -1.0f);
  {
    vtkNew<vtkTextureObject> texture;
    texture->SetContext(gl);
    texture->SetInternalFormat(GL_RGBA32F);
    texture->SetFormat(GL_RGBA);
    texture->SetDataType(GL_FLOAT);
    texture->Allocate2D(Width, Height, 4, VTK_FLOAT);
    vtkNew<vtkOpenGLFramebufferObject> fbo;
    fbo->SetContext(gl);
    fbo->SaveCurrentBindingsAndBuffers();
    fbo->Bind();
    fbo->AddColorAttachment(0, texture);
    fbo->ActivateDrawBuffer(0);
    fbo->ActivateReadBuffer(0);
    if (!fbo->CheckFrameBufferStatus(GL_FRAMEBUFFER))
    {
      std::cerr << "ERROR: incomplete float framebuffer\n";
      return EXIT_FAILURE;
    }
    glViewport(0, 0, Width, Height);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    vtkOpenGLQuadHelper quad(gl, nullptr, fragment.c_str(), "");
    if (!quad.Program || !quad.Program->GetCompiled())
    {
      std::cerr << "ERROR: the random-number shader does not compile\n";
      return EXIT_FAILURE;
    }
    gl->GetShaderCache()->ReadyShaderProgram(quad.Program);
    quad.Render();
    glFinish();
    glReadPixels(0, 0, Width, Height, GL_RGBA, GL_FLOAT, pixels.data());
    quad.ReleaseGraphicsResources(gl);
    fbo->RestorePreviousBindingsAndBuffers();
    texture->ReleaseGraphicsResources(gl);
  }

  const std::vector<float> expected = Expected(0);
  const std::vector<float> otherSeed = Expected(1);
  const char* names[4] = { "fragmentUniform", "stratifiedUniform", "surfaceFragmentUniform",
    "surfaceStratifiedUniform" };
  spt::test::Expectations check;
  for (int f = 0; f < 4; ++f)
  {
    int equal = 0, equalOther = 0;
    for (int p = 0; p < Width * Height; ++p)
    {
      equal += Bits(pixels[4 * p + f]) == Bits(expected[4 * p + f]) ? 1 : 0;
      equalOther += Bits(pixels[4 * p + f]) == Bits(otherSeed[4 * p + f]) ? 1 : 0;
    }
    std::printf("%s: %d of %d pixels equal to sptRandom.h bit for bit (with the seed + 1: %d)\n",
      names[f], equal, Width * Height, equalOther);
    check(equal == Width * Height, (std::string(names[f]) + " equal on every pixel").c_str());
    check(equalOther < Width * Height / 100,
      (std::string(names[f]) + " different from another seed's (the comparison can fail)").c_str());
  }
  return check.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
