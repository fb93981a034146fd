#include "sptPointNormals.h"

#include "sptShading.h"
#include "sptTetrahedralMesh.h"

namespace spt
{
//------------------------------------------------------------------------------
void PrepareCellGradientFields(const TetrahedralMesh& mesh, const std::vector<Vec3>& placed,
  const std::vector<vtkIdType>& tetrahedra, std::vector<CellGradientField>& fields)
{
  // The vertex gradients of the placed mesh: world axes, the same weights.
  TetrahedralMesh world;
  world.Tetrahedra = mesh.Tetrahedra;
  world.Scalars = mesh.Scalars;
  world.CellScalars = mesh.CellScalars;
  world.Points.resize(3 * placed.size());
  for (std::size_t p = 0; p < placed.size(); ++p)
  {
    std::copy(placed[p].begin(), placed[p].end(), &world.Points[3 * p]);
  }
  std::vector<double> vertexGradients;
  ComputeVertexGradients(world, vertexGradients);

  fields.assign(tetrahedra.size(), CellGradientField());
  for (std::size_t c = 0; c < tetrahedra.size(); ++c)
  {
    const vtkIdType* ids = &mesh.Tetrahedra[4 * tetrahedra[c]];
    double p[4][3];
    for (int v = 0; v < 4; ++v)
    {
      std::copy(placed[ids[v]].begin(), placed[ids[v]].end(), p[v]);
    }
    CellGradientField& field = fields[c];
    for (int i = 0; i < 3; ++i)
    {
      const double values[4] = { vertexGradients[3 * ids[0] + i], vertexGradients[3 * ids[1] + i],
        vertexGradients[3 * ids[2] + i], vertexGradients[3 * ids[3] + i] };
      double row[3];
      LinearGradient(p, values, row); // zero for a cell without volume
      double atVertex0 = values[0];
      for (int k = 0; k < 3; ++k)
      {
        field.Jacobian[3 * i + k] = row[k];
        atVertex0 -= row[k] * p[0][k];
      }
      field.Constant[i] = atVertex0;
    }
  }
}
}
