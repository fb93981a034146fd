// Depth compositing on two ranks when one rank's coverage pass cannot run:
// every rank ends the frame with an error (the failing rank its own, the
// other the agreement's), none waits in a collective the other never
// enters, and the next frame renders on both again.
//
// The two ranks are two processes (fork) joined by a socket pair; their
// controller is a vtkDummyController with a two-process communicator whose
// collectives are vtkCommunicator's own (sptTwoProcessCommunicator.h). The
// failure is forced through the mapper's test hook ReadyCoverageProgram. An
// alarm turns a hang into a failure.
#include "sptMapperView.h"
#include "sptTwoProcessCommunicator.h"

#include "vtkCamera.h"
#include "vtkDummyController.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLStochasticTetrahedraMapper.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"
#include "vtkVolume.h"

#include <csignal>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace
{
using spt::test::TwoProcessCommunicator;

/// The OpenGL mapper whose coverage pass fails while Fail is set.
class CoverageFailsMapper : public vtkOpenGLStochasticTetrahedraMapper
{
public:
  static CoverageFailsMapper* New();
  vtkTypeMacro(CoverageFailsMapper, vtkOpenGLStochasticTetrahedraMapper);
  bool Fail = false;
  int CoverageAttempts = 0;

protected:
  vtkShaderProgram* ReadyCoverageProgram(
    vtkOpenGLRenderWindow* window, const spt::ShaderVariant& variant) override
  {
    ++this->CoverageAttempts;
    return this->Fail ? nullptr : this->Superclass::ReadyCoverageProgram(window, variant);
  }
};
vtkStandardNewMacro(CoverageFailsMapper);

/// Whether the mean image has a visible pixel.
bool AnythingDrawn(vtkStochasticTetrahedraMapper* mapper)
{
  vtkNew<vtkImageData> mean;
  if (!mapper->GetLastImage(mean))
  {
    return false;
  }
  auto* rgba = vtkFloatArray::SafeDownCast(mean->GetPointData()->GetScalars());
  for (vtkIdType i = 3; rgba && i < rgba->GetNumberOfValues(); i += 4)
  {
    if (rgba->GetValue(i) > 0.01f)
    {
      return true;
    }
  }
  return false;
}

/// The last message of errors, without VTK's "ERROR: In file, line" prefix.
std::string Brief(const std::string& errors)
{
  const std::size_t at = errors.rfind("): ");
  return at == std::string::npos ? errors : errors.substr(at + 3);
}

/// One rank's frames; its number of failed checks.
int RunRank(int rank, int socket, vtkUnstructuredGrid* grid)
{
  spt::test::Expectations expect;
  vtkNew<TwoProcessCommunicator> communicator;
  communicator->Connect(rank, socket);
  vtkNew<vtkDummyController> controller;
  controller->SetCommunicator(communicator);

  vtkNew<CoverageFailsMapper> mapper;
  mapper->SetController(controller);
  mapper->SetParallelCompositing(vtkStochasticTetrahedraMapper::PerRepetition);
  mapper->SetEstimatorToStratifiedCoverage();
  mapper->SetRepetitionCount(4);
  mapper->SetSeed(3);
  vtkNew<vtkTest::ErrorObserver> messages;
  mapper->AddObserver(vtkCommand::ErrorEvent, messages);
  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  window->SetSize(64, 64);
  vtkSmartPointer<vtkRenderer> renderer = spt::test::NewStochasticScene(grid, mapper);
  window->AddRenderer(renderer);
  const std::string who = "rank " + std::to_string(rank) + ": ";

  // 1. Both ranks render: the control (the check below can pass).
  window->Render();
  std::printf("%sframe 1: errors '%s', %lld bytes composited\n", who.c_str(),
    Brief(messages->GetErrorMessage()).c_str(), static_cast<long long>(mapper->GetCompositedBytes()));
  expect(!messages->GetError(), (who + "no error while both ranks render").c_str());
  expect(mapper->GetCompositedBytes() > 0, (who + "the ranks to composite").c_str());
  if (rank == 0)
  {
    expect(AnythingDrawn(mapper), (who + "the volume drawn").c_str());
  }

  // 2. Rank 1's coverage pass fails (a new view: a new ensemble and its pass).
  messages->Clear();
  mapper->Fail = rank == 1;
  renderer->GetActiveCamera()->Azimuth(15.0);
  const int attempts = mapper->CoverageAttempts;
  window->Render();
  const std::string errors = messages->GetErrorMessage();
  std::printf("%sframe 2: errors '%s'\n", who.c_str(), Brief(errors).c_str());
  expect(mapper->CoverageAttempts > attempts, (who + "the coverage pass to be readied").c_str());
  const std::string expected = rank == 1 ? "The coverage pass's shader did not compile"
                                         : "rank 1 could not render this frame";
  expect(errors.find(expected) != std::string::npos,
    (who + "an error saying '" + expected + "'").c_str());
  expect(mapper->GetAccumulatedRepetitionCount() == 0, (who + "no repetition drawn").c_str());

  // 3. The failure gone, both render again.
  messages->Clear();
  mapper->Fail = false;
  window->Render();
  std::printf("%sframe 3: errors '%s'\n", who.c_str(), Brief(messages->GetErrorMessage()).c_str());
  expect(!messages->GetError(), (who + "no error once the failure is gone").c_str());
  expect(mapper->GetAccumulatedRepetitionCount() == 4, (who + "the frame drawn again").c_str());
  return expect.Failures;
}
}

int TestStochasticRankFails(int argc, char* argv[])
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = spt::test::ReadDataset(argc, argv, "spx.vtu");
  if (!grid)
  {
    return EXIT_FAILURE;
  }
  int sockets[2];
  if (socketpair(AF_UNIX, SOCK_STREAM, 0, sockets) != 0)
  {
    std::perror("socketpair");
    return EXIT_FAILURE;
  }
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0)
  {
    std::perror("fork");
    return EXIT_FAILURE;
  }
  // A rank that waits for the other for a minute has hung: fail.
  alarm(60);
  if (child == 0)
  {
    close(sockets[0]);
    const int failures = RunRank(1, sockets[1], grid);
    std::fflush(nullptr);
    _exit(failures == 0 ? 0 : 1);
  }
  close(sockets[1]);
  const int failures = RunRank(0, sockets[0], grid);
  close(sockets[0]);
  int status = 0;
  if (waitpid(child, &status, 0) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    std::fprintf(stderr, "ERROR: rank 1 failed (%s %d)\n",
      WIFSIGNALED(status) ? "signal" : "exit status",
      WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
    return EXIT_FAILURE;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
