#include "sptCompositeLeaves.h"

#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkSmartPointer.h"

namespace spt
{
namespace
{
/// Calls visit(leaf) for every dataset of input until it returns false.
template <typename Visit>
void VisitLeaves(vtkDataObject* input, Visit visit)
{
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
      if (leaf && !visit(leaf))
      {
        return;
      }
    }
  }
  else if (auto* dataset = vtkDataSet::SafeDownCast(input))
  {
    visit(dataset);
  }
}
}

//------------------------------------------------------------------------------
std::vector<vtkDataSet*> DatasetLeaves(vtkDataObject* input)
{
  std::vector<vtkDataSet*> leaves;
  VisitLeaves(input, [&](vtkDataSet* leaf) {
    leaves.push_back(leaf);
    return true;
  });
  return leaves;
}

//------------------------------------------------------------------------------
vtkDataSet* FirstDatasetLeaf(vtkDataObject* input)
{
  vtkDataSet* first = nullptr;
  VisitLeaves(input, [&](vtkDataSet* leaf) {
    first = leaf;
    return false;
  });
  return first;
}

//------------------------------------------------------------------------------
bool HasNoCells(vtkDataObject* input)
{
  if (auto* dataset = vtkDataSet::SafeDownCast(input))
  {
    return dataset->GetNumberOfCells() == 0;
  }
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    return composite->GetNumberOfCells() == 0;
  }
  return input == nullptr;
}
}
