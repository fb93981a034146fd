#include "sptExactMapperInputs.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

namespace spt
{
namespace
{
/// The first dataset of an input (a composite's first leaf): where an array
/// chosen by id is looked up.
vtkDataSet* FirstDataset(vtkDataObject* input)
{
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        return leaf;
      }
    }
    return nullptr;
  }
  return vtkDataSet::SafeDownCast(input);
}
}

//------------------------------------------------------------------------------
/// The array port shows, read as vtkStochasticTetrahedraMapper reads it: the
/// port's own selection if any, else the mapper's ScalarMode and array.
spt::ScalarSelection ReadSelection(vtkAbstractVolumeMapper* mapper, vtkInformation* portArray,
  int port, int portComponent, int mapperComponent, vtkDataObject* inputObject)
{
  spt::ScalarSelection selection;
  if (portArray && portArray->Has(vtkDataObject::FIELD_NAME()) &&
    portArray->Has(vtkAlgorithm::INPUT_PORT()) &&
    portArray->Get(vtkAlgorithm::INPUT_PORT()) == port)
  {
    selection.ArrayName = portArray->Get(vtkDataObject::FIELD_NAME());
    const int association = portArray->Has(vtkDataObject::FIELD_ASSOCIATION())
      ? portArray->Get(vtkDataObject::FIELD_ASSOCIATION())
      : vtkDataObject::FIELD_ASSOCIATION_POINTS;
    selection.Association = association == vtkDataObject::FIELD_ASSOCIATION_CELLS
      ? spt::ScalarSelection::CellData
      : spt::ScalarSelection::PointData;
    selection.Component = portComponent;
    return selection;
  }
  vtkDataSet* input = FirstDataset(inputObject);
  const int mode = mapper->GetScalarMode();
  const bool byField =
    mode == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA || mode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA;
  bool cells = mode == VTK_SCALAR_MODE_USE_CELL_DATA || mode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA;
  if (mode == VTK_SCALAR_MODE_DEFAULT && input && !input->GetPointData()->GetScalars() &&
    input->GetCellData()->GetScalars())
  {
    cells = true; // as VTK's mappers do: point scalars if any, else cell scalars
  }
  selection.Association = cells ? spt::ScalarSelection::CellData : spt::ScalarSelection::PointData;
  if (byField && mapper->GetArrayAccessMode() == VTK_GET_ARRAY_BY_NAME && mapper->GetArrayName())
  {
    selection.ArrayName = mapper->GetArrayName();
  }
  else if (byField)
  {
    vtkFieldData* data = input ? (cells ? static_cast<vtkFieldData*>(input->GetCellData())
                                        : static_cast<vtkFieldData*>(input->GetPointData()))
                               : nullptr;
    const char* arrayName = data && data->GetAbstractArray(mapper->GetArrayId())
      ? data->GetAbstractArray(mapper->GetArrayId())->GetName()
      : nullptr;
    selection.ArrayName = arrayName ? arrayName : "";
  }
  selection.Component = mapperComponent;
  return selection;
}
}
