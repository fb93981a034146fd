/**
 * @file sptCompositeLeaves.h
 * @brief The datasets of a mapper's input: the dataset itself, or the leaves
 *        of a composite dataset (the sub-domains of a parallel simulation),
 *        in the composite's order.
 */
#ifndef sptCompositeLeaves_h
#define sptCompositeLeaves_h

#include "sptStochasticModelModule.h" // For export macro

#include <vector>

class vtkDataObject;
class vtkDataSet;

namespace spt
{
/// input itself if it is a dataset, else every dataset leaf of a composite
/// (other leaves skipped); empty for anything else.
SPTSTOCHASTICMODEL_EXPORT std::vector<vtkDataSet*> DatasetLeaves(vtkDataObject* input);

/// The first of DatasetLeaves(input) (where an array chosen by id is looked
/// up), or nullptr.
SPTSTOCHASTICMODEL_EXPORT vtkDataSet* FirstDatasetLeaf(vtkDataObject* input);

/// Whether input (a dataset or a composite of them) holds no cell at all.
SPTSTOCHASTICMODEL_EXPORT bool HasNoCells(vtkDataObject* input);
}

#endif
