/**
 * @file sptTwoProcessCommunicator.h
 * @brief Two ranks of a parallel test as two processes (fork) joined by a
 *        socket pair: a vtkCommunicator whose collectives are
 *        vtkCommunicator's own (built on Send and Receive), for a
 *        vtkDummyController (TestStochasticRankFails, TestStochasticTrackParallel).
 */
#ifndef sptTwoProcessCommunicator_h
#define sptTwoProcessCommunicator_h

#include "vtkAbstractArray.h"
#include "vtkCommunicator.h"
#include "vtkObjectFactory.h"

#include <cstdio>
#include <sys/socket.h>
#include <unistd.h>

namespace spt
{
namespace test
{
/// Two processes, one socket: messages arrive in the order they were sent,
/// which is all vtkCommunicator's collectives need between two ranks.
class TwoProcessCommunicator : public vtkCommunicator
{
public:
  static TwoProcessCommunicator* New();
  vtkTypeMacro(TwoProcessCommunicator, vtkCommunicator);

  void Connect(int rank, int socket)
  {
    this->LocalProcessId = rank;
    this->MaximumNumberOfProcesses = 2;
    this->NumberOfProcesses = 2;
    this->Socket = socket;
  }

  int SendVoidArray(const void* data, vtkIdType length, int type, int, int tag) override
  {
    const long long header[3] = { tag, type, length };
    return this->Write(header, sizeof(header)) &&
      this->Write(data, static_cast<std::size_t>(length) * vtkAbstractArray::GetDataTypeSize(type));
  }

  int ReceiveVoidArray(void* data, vtkIdType maxLength, int type, int, int tag) override
  {
    long long header[3] = { 0, 0, 0 };
    if (!this->Read(header, sizeof(header)) || header[0] != tag || header[1] != type ||
      header[2] > maxLength)
    {
      std::fprintf(stderr, "rank %d: unexpected message (tag %lld, expected %d)\n",
        this->LocalProcessId, header[0], tag);
      return 0;
    }
    this->Count = header[2];
    return this->Read(
      data, static_cast<std::size_t>(header[2]) * vtkAbstractArray::GetDataTypeSize(type));
  }

private:
  bool Write(const void* data, std::size_t bytes)
  {
    const char* at = static_cast<const char*>(data);
    while (bytes > 0)
    {
      const ssize_t n = ::write(this->Socket, at, bytes);
      if (n <= 0)
      {
        return false;
      }
      at += n;
      bytes -= static_cast<std::size_t>(n);
    }
    return true;
  }

  bool Read(void* data, std::size_t bytes)
  {
    char* at = static_cast<char*>(data);
    while (bytes > 0)
    {
      const ssize_t n = ::read(this->Socket, at, bytes);
      if (n <= 0)
      {
        return false;
      }
      at += n;
      bytes -= static_cast<std::size_t>(n);
    }
    return true;
  }

  int Socket = -1;
};
inline TwoProcessCommunicator* TwoProcessCommunicator::New()
{
  VTK_STANDARD_NEW_BODY(TwoProcessCommunicator);
}
}
}

#endif
