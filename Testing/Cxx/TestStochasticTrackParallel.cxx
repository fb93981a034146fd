// Depth compositing of the track-length estimator on two ranks against the
// serial image (sptDistributedEnsemble.h): spx's cells split in two halves by
// cell number, rank 0 the first, rank 1 the second, so that every cell keeps
// its serial number (the agreement's cell offset) and with it its random
// numbers. Each repetition's nearest particle over both ranks is then the
// serial one, and the tracks of both ranks' cells up to it add to the serial
// sums: the parallel image is the serial image of the same seed, up to the
// order of float additions. Checked per compositing mode (per repetition,
// all at once; both do the same for this estimator) and, as the control of
// the split, for stratified-coverage per repetition (its depth compositing is
// the serial estimator too),
// over two progressive renders (the second adds to the first's sum): the
// largest difference of any channel of the float mean (GetLastImage) at most
// 1e-4 (measured 1.7e-5: float additions in another order).
// Teeth: the serial image of another seed differs from the parallel one by
// more than 100 times that bound, and so does the serial image of rank 0's
// half alone (what the ranks' sums missing would give).
//
// The ranks are two processes (sptTwoProcessCommunicator.h); an alarm turns
// a hang into a failure.
#include "sptMapperView.h"
#include "sptTwoProcessCommunicator.h"

#include "vtkCamera.h"
#include "vtkDummyController.h"
#include "vtkExtractCells.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace
{
using Mapper = vtkStochasticTetrahedraMapper;
using spt::test::TwoProcessCommunicator;

// Per render (a full track batch of 16 and a part of one); two renders, the
// second adding to the first's sum.
constexpr int Repetitions = 18;
// The largest channel difference, parallel against serial: the float sums'
// rounding in another order (measured 1.7e-5), far below an 8-bit step.
constexpr double Bound = 1e-4;

/// The cells [first, last) of grid (their points, and the point data, kept).
vtkSmartPointer<vtkUnstructuredGrid> Cells(vtkUnstructuredGrid* grid, vtkIdType first, vtkIdType last)
{
  vtkNew<vtkExtractCells> extract;
  extract->SetInputData(grid);
  extract->AddCellRange(first, last - 1);
  extract->Update();
  return extract->GetOutput();
}

/// The whole grid's view: every rank's camera (and with it the clipping
/// range, so that window depths compare) and transfer functions.
struct Scene
{
  vtkCamera* Camera;
  vtkVolumeProperty* Property;
};

/// Two progressive renders of grid with the given settings; the float mean
/// after them (empty on rank 1, whose image is never composited).
std::vector<float> Render(const Scene& scene, vtkUnstructuredGrid* grid, int estimator,
  int compositing, unsigned int seed, vtkMultiProcessController* controller,
  spt::test::Expectations& expect, const std::string& who)
{
  spt::test::MapperView view(grid, Repetitions, seed);
  view.Renderer->GetActiveCamera()->DeepCopy(scene.Camera);
  view.Volume()->SetProperty(scene.Property);
  view.Mapper->SetEstimator(estimator);
  view.Mapper->ProgressiveRefinementOn();
  view.Mapper->SetParallelCompositing(compositing);
  view.Mapper->SetController(controller);
  vtkNew<vtkTest::ErrorObserver> messages;
  view.Mapper->AddObserver(vtkCommand::ErrorEvent, messages);
  view.Mapper->AddObserver(vtkCommand::WarningEvent, messages);
  view.Window->Render();
  view.Window->Render();
  expect(!messages->GetError() && !messages->GetWarning(),
    (who + "no error or warning (" + messages->GetErrorMessage() + messages->GetWarningMessage() +
      ")")
      .c_str());
  expect(view.Mapper->GetAccumulatedRepetitionCount() == 2 * Repetitions,
    (who + "the second render to add to the first").c_str());
  if (controller)
  {
    expect(view.Mapper->GetCompositedBytes() > 0, (who + "the ranks to composite").c_str());
  }
  return controller && controller->GetLocalProcessId() != 0
    ? std::vector<float>()
    : spt::test::EnsembleOf(view.Mapper);
}

/// The largest difference of any channel of two images of the same size.
double LargestDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  if (a.size() != b.size() || a.empty())
  {
    return HUGE_VAL;
  }
  double largest = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    largest = std::max(largest, std::abs(double(a[i]) - double(b[i])));
  }
  return largest;
}

/// One rank's renders (rank 0 also the serial ones and the checks); its failed checks.
int RunRank(int rank, int socket, vtkUnstructuredGrid* grid)
{
  spt::test::Expectations expect;
  vtkNew<TwoProcessCommunicator> communicator;
  communicator->Connect(rank, socket);
  vtkNew<vtkDummyController> controller;
  controller->SetCommunicator(communicator);
  const vtkIdType half = grid->GetNumberOfCells() / 2;
  vtkSmartPointer<vtkUnstructuredGrid> mine =
    rank == 0 ? Cells(grid, 0, half) : Cells(grid, half, grid->GetNumberOfCells());
  const std::string who = "rank " + std::to_string(rank) + ": ";
  spt::test::MapperView whole(grid, Repetitions); // never rendered
  const Scene scene{ whole.Renderer->GetActiveCamera(), whole.Property() };

  for (int estimator : { Mapper::TrackLength, Mapper::StratifiedCoverage })
  {
    const std::string name = Mapper::GetEstimatorName(estimator);
    const std::vector<float> serial =
      rank == 0 ? Render(scene, grid, estimator, Mapper::NoCompositing, 3, nullptr, expect, "serial: ")
                : std::vector<float>();
    for (int compositing : { Mapper::PerRepetition, Mapper::AllAtOnce })
    {
      if (estimator != Mapper::TrackLength && compositing == Mapper::AllAtOnce)
      {
        continue; // (the control needs one mode; ParaView's tests run both)
      }
      const std::string what = name + ", " + (compositing == Mapper::PerRepetition
                                                 ? "per repetition"
                                                 : "all repetitions at once");
      const std::vector<float> parallel =
        Render(scene, mine, estimator, compositing, 3, controller, expect, who + what + ": ");
      if (rank != 0)
      {
        continue;
      }
      const double difference = LargestDifference(parallel, serial);
      std::printf("%s: largest channel difference to the serial image %.3g (bound %.3g)\n",
        what.c_str(), difference, Bound);
      expect(difference <= Bound, (what + ": the serial image").c_str());
      if (estimator == Mapper::TrackLength && compositing == Mapper::PerRepetition)
      {
        // Teeth: another seed, and rank 0's half alone, are far off.
        const double seed = LargestDifference(parallel,
          Render(scene, grid, estimator, Mapper::NoCompositing, 4, nullptr, expect, "seed 4: "));
        const double alone = LargestDifference(parallel,
          Render(scene, mine, estimator, Mapper::NoCompositing, 3, nullptr, expect, "alone: "));
        std::printf("negative controls: serial seed 4 %.3g, rank 0's half alone %.3g\n", seed,
          alone);
        expect(seed > 100 * Bound, "another seed's serial image to differ (the check can fail)");
        expect(alone > 100 * Bound, "rank 0's half alone to differ (the ranks' sums add)");
      }
    }
  }
  return expect.Failures;
}
}

int TestStochasticTrackParallel(int argc, char* argv[])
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
  // A rank that waits for the other for three minutes has hung: fail.
  alarm(180);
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
