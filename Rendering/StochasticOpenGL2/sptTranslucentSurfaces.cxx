#include "sptTranslucentSurfaces.h"

#include "sptEnsembleKey.h"
#include "sptShaderVariant.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkBoundingBox.h"
#include "vtkMatrix4x4.h"
#include "vtkObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSetGet.h"
#include "vtkTextureObject.h"

#include "sptRandomNumbers.h"
#include "sptTranslucentSurfaceFS.h"
#include "sptTranslucentSurfaceVS.h"

#include <sstream>

namespace
{
void Splice(std::string& text, const std::string& marker, const std::string& with)
{
  const std::size_t at = text.find(marker);
  if (at != std::string::npos)
  {
    text.replace(at, marker.size(), with);
  }
}

/// What VTK would draw for actor that the stochastic path draws otherwise.
std::string Unsupported(vtkActor* actor)
{
  vtkProperty* property = actor->GetProperty();
  std::ostringstream what;
  if (property->GetLighting())
  {
    what << " lighting (drawn unlit with the property's colour; LightingOff() says so)";
  }
  if (actor->GetTexture() || property->GetNumberOfTextures() > 0)
  {
    what << (what.tellp() > 0 ? ";" : "") << " textures (not applied)";
  }
  if (property->GetRepresentation() != VTK_SURFACE)
  {
    what << (what.tellp() > 0 ? ";" : "")
         << " a points or wireframe representation (drawn as a surface)";
  }
  return what.str();
}
}

namespace spt
{
TranslucentSurfaces::TranslucentSurfaces() = default;
TranslucentSurfaces::~TranslucentSurfaces() = default;

//------------------------------------------------------------------------------
bool TranslucentSurfaces::Prepare(vtkOpenGLRenderWindow* window, vtkRenderer* renderer,
  vtkActorCollection* actors, vtkObject* reporter)
{
  this->Drawn.clear();
  std::map<vtkActor*, std::unique_ptr<SurfaceBuffers>> kept;
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    if (!actor->GetVisibility())
    {
      continue;
    }
    auto found = this->Buffers.find(actor);
    std::unique_ptr<SurfaceBuffers> buffers =
      found != this->Buffers.end() ? std::move(found->second) : std::unique_ptr<SurfaceBuffers>(new SurfaceBuffers);
    std::string error;
    if (!buffers->Update(window, actor, error))
    {
      vtkErrorWithObjectMacro(reporter, "Translucent actor " << actor << " is not drawn: " << error << ".");
      continue;
    }
    if (this->Warned.insert(actor).second)
    {
      const std::string unsupported = Unsupported(actor);
      if (!unsupported.empty())
      {
        vtkWarningWithObjectMacro(reporter, "Translucent actor "
            << actor << " uses what the stochastic buffer does not reproduce:" << unsupported
            << ".");
      }
      if (renderer->GetActors()->IsItemPresent(actor))
      {
        vtkWarningWithObjectMacro(reporter, "Translucent actor "
            << actor << " is in the renderer too, which draws it in its own translucent pass: "
            << "it shows twice. Give it to the mapper only.");
      }
    }
    this->Drawn.push_back(actor);
    kept[actor] = std::move(buffers);
  }
  for (auto& entry : this->Buffers)
  {
    if (entry.second)
    {
      this->RetiredUploads += entry.second->GetNumberOfUploads();
      entry.second->ReleaseGraphicsResources(window);
    }
  }
  this->Buffers.swap(kept);
  return !this->Drawn.empty();
}

//------------------------------------------------------------------------------
void TranslucentSurfaces::AddToKey(EnsembleKey& key) const
{
  for (vtkActor* actor : this->Drawn)
  {
    std::ostringstream id;
    id << "|surface " << actor;
    key.Settings += id.str();
    const SurfaceBuffers& buffers = *this->Buffers.at(actor);
    key.Times.push_back(static_cast<vtkMTimeType>(buffers.GetNumberOfUploads()));
    const double* matrix = actor->GetMatrix()->GetData();
    key.Matrices.insert(key.Matrices.end(), matrix, matrix + 16);
  }
}

//------------------------------------------------------------------------------
bool TranslucentSurfaces::GetBounds(double bounds[6]) const
{
  vtkBoundingBox box;
  for (vtkActor* actor : this->Drawn)
  {
    const double* own = this->Buffers.at(actor)->GetBounds();
    if (own[0] > own[1])
    {
      continue;
    }
    vtkMatrix4x4* matrix = actor->GetMatrix();
    for (int corner = 0; corner < 8; ++corner)
    {
      double in[4] = { own[corner & 1], own[2 + ((corner >> 1) & 1)], own[4 + ((corner >> 2) & 1)],
        1.0 };
      double out[4];
      matrix->MultiplyPoint(in, out);
      box.AddPoint(out[0] / out[3], out[1] / out[3], out[2] / out[3]);
    }
  }
  if (!box.IsValid())
  {
    return false;
  }
  box.GetBounds(bounds);
  return true;
}

//------------------------------------------------------------------------------
bool TranslucentSurfaces::Draw(vtkOpenGLRenderWindow* window, const ShaderVariant& variant,
  vtkMatrix4x4* eyeToClip, vtkMatrix4x4* worldToEye, vtkTextureObject* opaqueDepth,
  int repetition, unsigned int seed, vtkTextureObject* const* particleDepths)
{
  // Only the features the surface shader has: the rest of the cells'
  // variant changes nothing here.
  std::string defines;
  if (variant.OpaqueDepth)
  {
    defines += "#define SPT_OPAQUE_DEPTH\n";
  }
  if (variant.CoveragePass)
  {
    defines += "#define SPT_COVERAGE_PASS\n";
  }
  else if (variant.TrackPass)
  {
    defines += "#define SPT_TRACK_PASS\n";
  }
  else if (variant.Stratified)
  {
    defines += "#define SPT_STRATIFIED\n";
  }
  this->ShaderDefines = defines;
  std::string fragment = sptTranslucentSurfaceFS;
  Splice(fragment, "//SPT::Defines", defines);
  Splice(fragment, "//SPT::Random", sptRandomNumbers);
  vtkShaderProgram* program =
    window->GetShaderCache()->ReadyShaderProgram(sptTranslucentSurfaceVS, fragment.c_str(), "");
  if (!program)
  {
    return false;
  }
  vtkNew<vtkMatrix4x4> transposed; // GLSL reads column-major
  vtkMatrix4x4::Transpose(eyeToClip, transposed);
  program->SetUniformMatrix("eyeToClip", transposed);
  if (variant.TrackPass && particleDepths)
  {
    // The batch's size comes as the repetition.
    program->SetUniformi("trackCount", repetition);
    for (int i = 0; i < 4; ++i)
    {
      particleDepths[i]->Activate();
      const std::string name = "particleDepths" + std::to_string(i);
      program->SetUniformi(name.c_str(), particleDepths[i]->GetTextureUnit());
    }
  }
  if (!variant.CoveragePass && !variant.TrackPass)
  {
    program->SetUniformi("repetition", repetition);
    program->SetUniformi("seed", static_cast<int>(seed));
  }
  if (variant.OpaqueDepth && opaqueDepth)
  {
    opaqueDepth->Activate();
    program->SetUniformi("opaqueDepth", opaqueDepth->GetTextureUnit());
  }
  // No two triangles share random numbers (nor two ranks' triangles).
  int triangleOffset = static_cast<int>(this->FirstTriangle);
  for (vtkActor* actor : this->Drawn)
  {
    SurfaceBuffers& buffers = *this->Buffers.at(actor);
    buffers.Draw(program, worldToEye, actor->GetMatrix(), triangleOffset);
    triangleOffset += static_cast<int>(buffers.GetNumberOfTriangles());
  }
  if (variant.OpaqueDepth && opaqueDepth)
  {
    opaqueDepth->Deactivate();
  }
  if (variant.TrackPass && particleDepths)
  {
    for (int i = 0; i < 4; ++i)
    {
      particleDepths[i]->Deactivate();
    }
  }
  ++this->Draws;
  return true;
}

//------------------------------------------------------------------------------
long long TranslucentSurfaces::GetNumberOfUploads() const
{
  long long uploads = this->RetiredUploads;
  for (const auto& entry : this->Buffers)
  {
    uploads += entry.second->GetNumberOfUploads();
  }
  return uploads;
}

//------------------------------------------------------------------------------
vtkIdType TranslucentSurfaces::GetNumberOfTriangles() const
{
  vtkIdType triangles = 0;
  for (vtkActor* actor : this->Drawn)
  {
    triangles += this->Buffers.at(actor)->GetNumberOfTriangles();
  }
  return triangles;
}

//------------------------------------------------------------------------------
std::size_t TranslucentSurfaces::GetGPUBytes() const
{
  std::size_t bytes = 0;
  for (const auto& entry : this->Buffers)
  {
    bytes += entry.second->GetGPUBytes();
  }
  return bytes;
}

//------------------------------------------------------------------------------
void TranslucentSurfaces::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& entry : this->Buffers)
  {
    this->RetiredUploads += entry.second->GetNumberOfUploads();
    entry.second->ReleaseGraphicsResources(window);
  }
  this->Buffers.clear();
  this->Drawn.clear();
}
}
