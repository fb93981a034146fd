/**
 * @file   sptSceneData.h
 * @brief  What vtkStochasticScene reads and converts: a scene's dataset
 *         files, and the opacity convention of vtkProjectedTetrahedraMapper.
 */
#ifndef sptSceneData_h
#define sptSceneData_h

#include "vtkSmartPointer.h"

#include <string>

class vtkDataObject;
class vtkVolumeProperty;

namespace spt
{
struct SceneVolume;

/**
 * The same colours, with the opacity a(s) replaced by a'(s) = -ln(1 - a(s)),
 * sampled at every breakpoint and 512 points between: what
 * vtkProjectedTetrahedraMapper needs to give the opacity VTK documents. It
 * reads a as an extinction, alpha = 1 - exp(-a l / u) (docs/model.md section 2);
 * with a' it gives 1 - (1 - a)^(l / u), as the reference does.
 */
vtkSmartPointer<vtkVolumeProperty> NewExtinctionProperty(vtkVolumeProperty* property);

/**
 * Gives property a scene volume's "shade" and "gradient_opacity" (component
 * 0). False with error on bad input. "normals": "point" is a mapper setting
 * (vtkTetrahedraVolumeMapper::SetPointNormals), not the property's.
 */
bool ApplySceneShading(const SceneVolume& volume, vtkVolumeProperty* property, std::string& error);

/// Reads a VTK XML (.vt?) or legacy (.vtk) dataset; nullptr with error set.
vtkSmartPointer<vtkDataObject> ReadDataObject(const std::string& path, std::string& error);
}

#endif
