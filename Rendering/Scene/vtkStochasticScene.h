/**
 * @class   vtkStochasticScene
 * @brief   A scene file read into VTK objects: the volumes' grids, properties
 *          and matrices, the opaque surfaces, the camera, size and background.
 *
 * The format is the contract of spt-render and spt-bench (docs/scene-format.md,
 * parsed by spt::ParseSceneDescription). ${DATA} in a path
 * expands to DataDirectory if set, else the environment variable SPT_DATA_DIR,
 * else the data folder this build was configured with.
 *
 * ConfigureCamera() is the one place the camera is made, so the reference,
 * the mapper, the benchmark and the tests all render exactly the same view.
 *
 * @sa vtkStochasticReferenceRenderer vtkStochasticTetrahedraMapper
 */
#ifndef vtkStochasticScene_h
#define vtkStochasticScene_h

#include "sptRenderingSceneModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For the internals
#include <string> // For the error message

class vtkPlaneCollection;
class vtkAbstractVolumeMapper;
class vtkStochasticTetrahedraMapper;
class vtkExactTetrahedraMapper;
class vtkCamera;
class vtkMatrix4x4;
class vtkRenderer;
class vtkVolume;
class vtkActor;
class vtkPolyData;
class vtkUnstructuredGrid;
class vtkVolumeProperty;

class SPTRENDERINGSCENE_EXPORT vtkStochasticScene : public vtkObject
{
public:
  static vtkStochasticScene* New();
  vtkTypeMacro(vtkStochasticScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Folder that ${DATA} stands for; empty: SPT_DATA_DIR, else the build's default.
  vtkSetStringMacro(DataDirectory);
  vtkGetStringMacro(DataDirectory);
  ///@}

  /// The data folder ${DATA} expands to now.
  std::string GetEffectiveDataDirectory();

  /**
   * Parse the scene file and read every dataset it names. Returns false and
   * sets the error message (naming the key or file) on any problem; nothing
   * of a previous scene is kept.
   */
  bool ReadFile(const char* path);

  /// As ReadFile, from JSON text; relative paths are taken from baseDirectory.
  bool ReadString(const char* json, const char* baseDirectory);

  /// Why the last ReadFile/ReadString failed.
  const char* GetErrorMessage();

  ///@{
  /// Image size (pixels) and background colour.
  int GetWidth();
  int GetHeight();
  void SetSize(int width, int height);
  void GetBackground(double rgb[3]);
  ///@}

  ///@{
  /// The volumes, in file order.
  int GetNumberOfVolumes();
  vtkUnstructuredGrid* GetVolumeGrid(int index);
  const char* GetVolumeArrayName(int index);
  int GetVolumeAssociation(int index); ///< 0 point, 1 cell
  int GetVolumeComponent(int index);   ///< -1 magnitude
  vtkVolumeProperty* GetVolumeProperty(int index);
  vtkMatrix4x4* GetVolumeMatrix(int index); ///< nullptr when the scene gives no transform
  /// Shaded with "normals": "point" (the mapper's PointNormals; the
  /// reference's SetVolumePointNormals).
  bool GetVolumePointNormals(int index);
  ///@}

  ///@{
  /// The surfaces (outer surfaces of whatever datasets were named).
  int GetNumberOfSurfaces();
  vtkPolyData* GetSurface(int index);
  void GetSurfaceColor(int index, double rgb[3]);
  /// In [0, 1]: the fraction absorbed at each crossing; 1 is opaque (1 for a bad index).
  double GetSurfaceOpacity(int index);
  ///@}

  /**
   * The scene's clipping planes ("clip"; world coordinates, the side the
   * normal points to kept), which clip every volume and no surface: an empty
   * collection when the scene has none. NewVolume and NewMultiVolume give
   * the mapper a copy of them (vtkAbstractMapper::SetClippingPlanes: what
   * is done to the mapper's planes leaves the scene's alone); give them to
   * the reference with SetVolumeClippingPlanes.
   */
  vtkPlaneCollection* GetClippingPlanes();

  /// Union of the volumes' bounds after their transforms.
  void GetVolumeBounds(double bounds[6]);

  /**
   * Set camera to the scene's camera for the scene's size: explicit vectors,
   * or VTK's default camera reset to the volumes' bounds and turned as the
   * file says (ResetCamera, Azimuth, Elevation, OrthogonalizeViewUp, Zoom,
   * ResetCameraClippingRange), and the clipping range if given.
   */
  void ConfigureCamera(vtkCamera* camera);

  /**
   * A new vtkVolume (the caller owns it) showing volume index through mapper:
   * the mapper gets the grid and the array selection (point or cell field data
   * by name; the component too when it is a vtkStochasticTetrahedraMapper
   * or a vtkExactTetrahedraMapper), the
   * volume the property and the matrix. A vtkProjectedTetrahedraMapper gets
   * the same colours with the opacity turned into its own convention
   * (a' = -ln(1 - a), docs/model.md section 2), so that it draws the opacity VTK
   * documents and its error against the reference is a fair comparison.
   */
  vtkVolume* NewVolume(int index, vtkAbstractVolumeMapper* mapper);

  /**
   * A new vtkStochasticMultiVolume (the caller owns it) showing every volume
   * of the scene through one stochastic mapper, in one shared buffer: volume
   * i goes to input port i with its own array (SelectInputScalarArray), and
   * the multi-volume's volume i holds its property and matrix. nullptr (with
   * an error) when the scene has more volumes than the mapper has ports.
   */
  vtkVolume* NewMultiVolume(vtkStochasticTetrahedraMapper* mapper);

  /// The same for the exact CPU mapper (vtkExactTetrahedraMapper has the
  /// same ports and per-port arrays).
  vtkVolume* NewMultiVolume(vtkExactTetrahedraMapper* mapper);

  /**
   * A new flat, unlit vtkActor (the caller owns it) showing surface index as
   * the reference draws it: the surface's colour and opacity on its
   * property, scalar colouring off. nullptr (with an error) for a bad index.
   */
  vtkActor* NewSurfaceActor(int index);

  /// Which surfaces AddSurfaceActors adds.
  enum SurfaceSelection
  {
    AllSurfaces = 0,
    OpaqueSurfaces = 1,     ///< opacity 1
    TranslucentSurfaces = 2 ///< opacity below 1
  };

  /**
   * Adds the surfaces (all of them, or the opaque or the translucent ones) to
   * renderer as NewSurfaceActor makes them: VTK then draws the translucent
   * ones in its own translucent pass (blending or depth peeling), apart from
   * the volumes. For the stochastic mapper, give translucent actors to
   * vtkStochasticTetrahedraMapper::AddTranslucentActor instead.
   */
  void AddSurfaceActors(vtkRenderer* renderer, int which = AllSurfaces);

  /**
   * Gives the translucent surfaces (opacity below 1) to mapper as
   * NewSurfaceActor makes them (AddTranslucentActor), so that they are drawn
   * in the volumes' stochastic buffer; with AddSurfaceActors(renderer,
   * OpaqueSurfaces) that draws the whole scene as the reference does.
   */
  void AddTranslucentSurfaceActors(vtkStochasticTetrahedraMapper* mapper);

protected:
  vtkStochasticScene();
  ~vtkStochasticScene() override;

  char* DataDirectory = nullptr;

private:
  vtkStochasticScene(const vtkStochasticScene&) = delete;
  void operator=(const vtkStochasticScene&) = delete;

  bool Load(const std::string& text, const std::string& baseDirectory);
#ifndef __VTK_WRAP__
  /// NewMultiVolume for either mapper (they share the port interface).
  template <typename Mapper>
  vtkVolume* NewMultiVolumeOf(Mapper* mapper);
#endif

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
