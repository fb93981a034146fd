#include "vtkOpenGLStochasticTetrahedraMapper.h"

#include "vtkObjectFactory.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkOpenGLStochasticTetrahedraMapper);

//------------------------------------------------------------------------------
vtkOpenGLStochasticTetrahedraMapper::vtkOpenGLStochasticTetrahedraMapper() = default;

//------------------------------------------------------------------------------
vtkOpenGLStochasticTetrahedraMapper::~vtkOpenGLStochasticTetrahedraMapper() = default;

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::Render(vtkRenderer*, vtkVolume*)
{
  vtkUnstructuredGridBase* input = this->GetInput();
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("No input, or an input without cells: nothing to render.");
    return;
  }
  vtkErrorMacro("The GPU path of stochastic projected tetrahedra is not implemented in this "
                "version; nothing is drawn.");
}

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::ReleaseGraphicsResources(vtkWindow*)
{
  // No graphics resources are held yet.
}

//------------------------------------------------------------------------------
void vtkOpenGLStochasticTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
