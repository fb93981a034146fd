#include "sptDistributedEnsemble.h"

#include "sptEnsembleBuffers.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"

#include <algorithm>

namespace spt
{
//------------------------------------------------------------------------------
bool DistributedEnsemble::IsParallel(vtkMultiProcessController* controller)
{
  return controller && controller->GetNumberOfProcesses() > 1;
}

//------------------------------------------------------------------------------
bool DistributedEnsemble::Agree(
  vtkMultiProcessController* controller, const FrameTerms& local, FrameAgreement& agreement)
{
  const int ranks = controller->GetNumberOfProcesses();
  long long mine[FrameTerms::Size];
  local.Pack(mine);
  std::vector<long long> all(static_cast<std::size_t>(ranks) * FrameTerms::Size);
  this->Bytes += static_cast<long long>(sizeof(mine));
  if (!controller->AllGather(mine, all.data(), FrameTerms::Size))
  {
    agreement = FrameAgreement();
    agreement.Error = "the ranks could not exchange their frame descriptions";
    return false;
  }
  agreement = AgreeOnFrame(all, ranks, controller->GetLocalProcessId());
  return agreement.Agreed;
}

//------------------------------------------------------------------------------
void DistributedEnsemble::BeginFrame(
  vtkMultiProcessController* controller, int regionPixels, int batchSize)
{
  this->Controller = controller;
  this->Rank = controller->GetLocalProcessId();
  this->Pixels = regionPixels;
  this->BatchSize = std::max(1, batchSize);
  this->Batched = 0;
  const std::size_t n = static_cast<std::size_t>(regionPixels);
  this->Keys.resize(n * this->BatchSize);
  this->ReducedKeys.resize(n * this->BatchSize);
  this->Colours.resize(4 * n * this->BatchSize);
  this->Depth.resize(n);
  this->Winners.resize(4 * n);
  this->Composited.resize(4 * n);
}

//------------------------------------------------------------------------------
void DistributedEnsemble::ReadRepetition(EnsembleBuffers& ensemble)
{
  const std::size_t n = static_cast<std::size_t>(this->Pixels);
  float* colours = this->Colours.data() + 4 * n * this->Batched;
  DepthKey* keys = this->Keys.data() + n * this->Batched;
  if (n > 0)
  {
    ensemble.ReadParticles(colours, this->Depth.data());
  }
  for (std::size_t p = 0; p < n; ++p)
  {
    keys[p] = particleKey(this->Depth[p], this->Rank);
  }
  ++this->Batched;
}

//------------------------------------------------------------------------------
bool DistributedEnsemble::CompositeFullBatch(EnsembleBuffers& ensemble)
{
  return this->Batched < this->BatchSize || this->Composite(ensemble);
}

//------------------------------------------------------------------------------
bool DistributedEnsemble::EndFrame(EnsembleBuffers& ensemble)
{
  return this->Batched == 0 || this->Composite(ensemble);
}

//------------------------------------------------------------------------------
bool DistributedEnsemble::Composite(EnsembleBuffers& ensemble)
{
  const std::size_t n = static_cast<std::size_t>(this->Pixels);
  const vtkIdType keyCount = static_cast<vtkIdType>(n * this->Batched);
  // 1. Who holds the nearest particle, per pixel and repetition: every rank
  //    needs it to know which of its colours count.
  bool ok = true;
  if (n > 0)
  {
    this->Bytes += 8LL * keyCount;
    ok = this->Controller->AllReduce(
           this->Keys.data(), this->ReducedKeys.data(), keyCount, vtkCommunicator::MIN_OP) != 0;
  }
  // 2. This rank's winning colours over the batch, then their sum on rank 0.
  std::fill(this->Winners.begin(), this->Winners.end(), 0.0f);
  for (int r = 0; ok && r < this->Batched; ++r)
  {
    addWinningParticles(this->Colours.data() + 4 * n * r, this->ReducedKeys.data() + n * r,
      this->Rank, n, this->Winners.data());
  }
  if (ok && n > 0)
  {
    this->Bytes += 16LL * static_cast<long long>(n);
    ok = this->Controller->Reduce(this->Winners.data(), this->Composited.data(),
           static_cast<vtkIdType>(4 * n), vtkCommunicator::SUM_OP, 0) != 0;
  }
  this->Batched = 0;
  // 3. Rank 0's sum is the image; the others' sums are never shown, but each
  //    rank adds its own share so that its ensemble state stays the same.
  if (ok && n > 0)
  {
    ensemble.AddToSum(this->Rank == 0 ? this->Composited.data() : this->Winners.data());
  }
  return ok;
}

//------------------------------------------------------------------------------
void DistributedEnsemble::BeginTrackFrame(vtkMultiProcessController* controller, int regionPixels)
{
  this->Controller = controller;
  this->Rank = controller->GetLocalProcessId();
  this->Pixels = regionPixels;
  this->Batched = 0;
  const std::size_t n = static_cast<std::size_t>(regionPixels);
  this->TrackDepths.resize(n * EnsembleBuffers::TrackBatch);
  this->NearestDepths.resize(n * EnsembleBuffers::TrackBatch);
  this->SumBefore.resize(4 * n);
  this->SumAfter.resize(4 * n);
}

//------------------------------------------------------------------------------
void DistributedEnsemble::ReadRepetitionDepth(EnsembleBuffers& ensemble, int slot)
{
  const std::size_t n = static_cast<std::size_t>(this->Pixels);
  if (n > 0)
  {
    ensemble.ReadParticles(nullptr, this->TrackDepths.data() + n * slot);
  }
}

//------------------------------------------------------------------------------
bool DistributedEnsemble::ShareTrackDepths(EnsembleBuffers& ensemble, int count, bool& written)
{
  const std::size_t n = static_cast<std::size_t>(this->Pixels);
  written = n == 0;
  if (n == 0)
  {
    return true;
  }
  // t* is the nearest particle over every rank's cells and surfaces; window
  // depths compare across ranks (the agreement checked the projection).
  const vtkIdType values = static_cast<vtkIdType>(n * count);
  this->Bytes += 4LL * values;
  if (!this->Controller->AllReduce(this->TrackDepths.data(), this->NearestDepths.data(), values,
        vtkCommunicator::MIN_OP))
  {
    return false;
  }
  written = ensemble.WriteParticleDepths(this->NearestDepths.data(), count);
  ensemble.ReadSum(this->SumBefore.data());
  return true;
}

//------------------------------------------------------------------------------
bool DistributedEnsemble::ReduceTrack(EnsembleBuffers& ensemble)
{
  const std::size_t n = static_cast<std::size_t>(this->Pixels);
  if (n == 0)
  {
    return true;
  }
  // This rank's tracks of the batch: what its pass added to its sum (rank 0's
  // are in its sum already, so it hands in zeros).
  ensemble.ReadSum(this->SumAfter.data());
  for (std::size_t i = 0; i < 4 * n; ++i)
  {
    this->SumAfter[i] = this->Rank == 0 ? 0.0f : this->SumAfter[i] - this->SumBefore[i];
  }
  this->Bytes += 16LL * static_cast<long long>(n);
  if (!this->Controller->Reduce(this->SumAfter.data(), this->SumBefore.data(),
        static_cast<vtkIdType>(4 * n), vtkCommunicator::SUM_OP, 0))
  {
    return false;
  }
  if (this->Rank == 0)
  {
    ensemble.AddToSum(this->SumBefore.data());
  }
  return true;
}

//------------------------------------------------------------------------------
bool DistributedEnsemble::ReduceCoverage(
  vtkMultiProcessController* controller, EnsembleBuffers& ensemble)
{
  const std::size_t n = static_cast<std::size_t>(ensemble.GetRegionPixels());
  if (n == 0)
  {
    return true;
  }
  // Optical depths along a ray add, whichever rank's cells they cross.
  std::vector<float> local(4 * n), sum(4 * n);
  ensemble.ReadCoverage(local.data());
  this->Bytes += 16LL * static_cast<long long>(n);
  if (!controller->Reduce(
        local.data(), sum.data(), static_cast<vtkIdType>(4 * n), vtkCommunicator::SUM_OP, 0))
  {
    return false;
  }
  if (controller->GetLocalProcessId() == 0)
  {
    ensemble.WriteCoverage(sum.data());
  }
  return true;
}
}
