#include "sptDepthComposite.h"

#include <algorithm>
#include <sstream>

namespace spt
{
//------------------------------------------------------------------------------
void FrameTerms::Pack(long long* values) const
{
  const long long all[Size] = { this->Failed, this->Width, this->Height, this->Seed,
    this->Estimator, this->DepthMode, this->Compositing, this->Repetitions, this->Keep,
    this->Accumulated, this->Region[0], this->Region[1], this->Region[2], this->Region[3],
    this->DrawnCells, this->NearBits, this->FarBits };
  std::copy(all, all + Size, values);
}

//------------------------------------------------------------------------------
FrameTerms FrameTerms::Unpack(const long long* v)
{
  FrameTerms t;
  t.Failed = v[0];
  t.Width = v[1];
  t.Height = v[2];
  t.Seed = v[3];
  t.Estimator = v[4];
  t.DepthMode = v[5];
  t.Compositing = v[6];
  t.Repetitions = v[7];
  t.Keep = v[8];
  t.Accumulated = v[9];
  std::copy(v + 10, v + 14, t.Region);
  t.DrawnCells = v[14];
  t.NearBits = v[15];
  t.FarBits = v[16];
  return t;
}

namespace
{
bool EmptyRegion(const long long r[4])
{
  return r[2] <= r[0] || r[3] <= r[1];
}
}

//------------------------------------------------------------------------------
FrameAgreement AgreeOnFrame(const std::vector<long long>& gathered, int ranks, int rank)
{
  FrameAgreement out;
  if (ranks < 1 || gathered.size() < static_cast<std::size_t>(ranks) * FrameTerms::Size)
  {
    out.Error = "the ranks' frame descriptions are incomplete";
    return out;
  }
  std::vector<FrameTerms> terms;
  for (int r = 0; r < ranks; ++r)
  {
    terms.push_back(FrameTerms::Unpack(gathered.data() + r * FrameTerms::Size));
  }
  std::ostringstream error;
  std::vector<int> failed;
  for (int r = 0; r < ranks; ++r)
  {
    if (terms[r].Failed)
    {
      failed.push_back(r);
    }
  }
  if (!failed.empty())
  {
    error << (failed.size() == 1 ? "rank" : "ranks");
    for (std::size_t i = 0; i < failed.size(); ++i)
    {
      error << (i ? ", " : " ") << failed[i];
    }
    error << " could not render this frame (see " << (failed.size() == 1 ? "its" : "their")
          << " error); no rank draws it";
    out.Error = error.str();
    return out;
  }
  const FrameTerms& first = terms[0];
  for (int r = 1; r < ranks; ++r)
  {
    const FrameTerms& t = terms[r];
    const char* what = nullptr;
    std::ostringstream values;
    if (t.Width != first.Width || t.Height != first.Height)
    {
      what = "image size";
      values << first.Width << " x " << first.Height << " on rank 0, " << t.Width << " x "
             << t.Height << " on rank " << r;
    }
    else if (t.Seed != first.Seed)
    {
      what = "seed";
      values << first.Seed << " on rank 0, " << t.Seed << " on rank " << r;
    }
    else if (t.Estimator != first.Estimator)
    {
      what = "estimator";
      values << first.Estimator << " on rank 0, " << t.Estimator << " on rank " << r;
    }
    else if (t.DepthMode != first.DepthMode)
    {
      what = "depth mode";
      values << first.DepthMode << " on rank 0, " << t.DepthMode << " on rank " << r;
    }
    else if (t.Compositing != first.Compositing)
    {
      what = "compositing";
      values << first.Compositing << " on rank 0, " << t.Compositing << " on rank " << r;
    }
    else if (t.NearBits != first.NearBits || t.FarBits != first.FarBits)
    {
      what = "camera's clipping range";
      values << "rank " << r << " differs from rank 0: render every rank with the same camera";
    }
    if (what)
    {
      out.Error = std::string("the ranks disagree on the ") + what + " (" + values.str() +
        "); no rank draws this frame";
      return out;
    }
  }
  out.Agreed = true;
  out.Repetitions = static_cast<int>(first.Repetitions);
  out.Keep = true;
  bool anyRegion = false;
  long long region[4] = { 0, 0, 0, 0 };
  for (int r = 0; r < ranks; ++r)
  {
    const FrameTerms& t = terms[r];
    out.Repetitions = std::min(out.Repetitions, static_cast<int>(t.Repetitions));
    out.Keep = out.Keep && t.Keep && t.Accumulated == first.Accumulated;
    if (r < rank)
    {
      out.CellOffset += t.DrawnCells;
    }
    out.TotalCells += t.DrawnCells;
    if (!EmptyRegion(t.Region))
    {
      for (int i = 0; i < 2; ++i)
      {
        region[i] = anyRegion ? std::min(region[i], t.Region[i]) : t.Region[i];
        region[i + 2] = anyRegion ? std::max(region[i + 2], t.Region[i + 2]) : t.Region[i + 2];
      }
      anyRegion = true;
    }
  }
  std::copy(region, region + 4, out.Region);
  return out;
}
}
