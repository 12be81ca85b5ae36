#include "communicator.H"

#include <climits>
#include <cstdlib>
#include <string>
#include <type_traits>

#include "error.H"

#ifdef SWF_HAVE_MPI
#include <mpi.h>
#endif

namespace swf {

namespace {

#ifdef SWF_HAVE_MPI
// MPI counts are int: a larger message (2 GiB, 24 M particle records) would wrap.
int mpiCount(std::size_t n, const char* what)
{
    if (n > std::size_t(INT_MAX))
        fatal(std::string("parallel ") + what + ": a message of " + std::to_string(n) +
              " bytes is beyond MPI's int count (2 GiB); use more ranks");
    return int(n);
}

void check(int rc, const char* call)
{
    if (rc != MPI_SUCCESS) fatal(std::string(call) + " failed with MPI error " + std::to_string(rc));
}

constexpr int exchangeTag = 1501, knownTag = 1502;
#endif

} // namespace

bool Communicator::haveMpi()
{
#ifdef SWF_HAVE_MPI
    return true;
#else
    return false;
#endif
}

Communicator Communicator::world()
{
    Communicator c;
#ifdef SWF_HAVE_MPI
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) fatal("Communicator::world() before MPI was initialised: construct a ParallelRun first");
    MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
#endif
    return c;
}

namespace {

enum class Reduction { min, max, sum };

template<class T>
T allReduce(T v, Reduction op, int size)
{
#ifdef SWF_HAVE_MPI
    if (size == 1) return v;
    const MPI_Datatype type = std::is_same_v<T, double> ? MPI_DOUBLE : MPI_INT64_T;
    const MPI_Op mpiOp = op == Reduction::min ? MPI_MIN : op == Reduction::max ? MPI_MAX : MPI_SUM;
    T r = v;
    check(MPI_Allreduce(&v, &r, 1, type, mpiOp, MPI_COMM_WORLD), "MPI_Allreduce");
    return r;
#else
    return v;
#endif
}

} // namespace

double Communicator::min(double v) const { return allReduce(v, Reduction::min, size_); }
double Communicator::max(double v) const { return allReduce(v, Reduction::max, size_); }
double Communicator::sum(double v) const { return allReduce(v, Reduction::sum, size_); }
std::int64_t Communicator::min(std::int64_t v) const { return allReduce(v, Reduction::min, size_); }
std::int64_t Communicator::max(std::int64_t v) const { return allReduce(v, Reduction::max, size_); }
std::int64_t Communicator::sum(std::int64_t v) const { return allReduce(v, Reduction::sum, size_); }

namespace {

template<class T>
void allReduceInPlace(std::vector<T>& v, Reduction op, int size)
{
#ifdef SWF_HAVE_MPI
    if (size == 1 || v.empty()) return;
    const MPI_Datatype type = std::is_same_v<T, double> ? MPI_DOUBLE : MPI_INT64_T;
    const MPI_Op mpiOp = op == Reduction::min ? MPI_MIN : op == Reduction::max ? MPI_MAX : MPI_SUM;
    check(MPI_Allreduce(MPI_IN_PLACE, v.data(), mpiCount(v.size(), "reduction"), type, mpiOp, MPI_COMM_WORLD),
          "MPI_Allreduce");
#endif
}

} // namespace

void Communicator::sum(std::vector<std::int64_t>& v) const { allReduceInPlace(v, Reduction::sum, size_); }
void Communicator::sum(std::vector<double>& v) const { allReduceInPlace(v, Reduction::sum, size_); }
void Communicator::min(std::vector<double>& v) const { allReduceInPlace(v, Reduction::min, size_); }
void Communicator::max(std::vector<double>& v) const { allReduceInPlace(v, Reduction::max, size_); }

std::vector<unsigned char> Communicator::allGatherBytes(std::span<const unsigned char> mine,
                                                        std::vector<std::size_t>* offsets) const
{
    std::vector<std::size_t> off(std::size_t(size_) + 1, 0);
#ifdef SWF_HAVE_MPI
    std::int64_t n = std::int64_t(mine.size());
    std::vector<std::int64_t> sizes(static_cast<std::size_t>(size_));
    check(MPI_Allgather(&n, 1, MPI_INT64_T, sizes.data(), 1, MPI_INT64_T, MPI_COMM_WORLD), "MPI_Allgather");
    std::vector<int> counts(static_cast<std::size_t>(size_)), displs(static_cast<std::size_t>(size_));
    for (int r = 0; r < size_; ++r) off[std::size_t(r) + 1] = off[std::size_t(r)] + std::size_t(sizes[std::size_t(r)]);
    for (int r = 0; r < size_; ++r)
    {
        counts[std::size_t(r)] = mpiCount(std::size_t(sizes[std::size_t(r)]), "allGather");
        displs[std::size_t(r)] = mpiCount(off[std::size_t(r)], "allGather");
    }
    std::vector<unsigned char> all(off.back());
    mpiCount(off.back(), "allGather");
    check(MPI_Allgatherv(mine.data(), counts[std::size_t(rank_)], MPI_BYTE, all.data(), counts.data(), displs.data(),
                         MPI_BYTE, MPI_COMM_WORLD),
          "MPI_Allgatherv");
#else
    off[1] = mine.size();
    std::vector<unsigned char> all(mine.begin(), mine.end());
#endif
    if (offsets) *offsets = std::move(off);
    return all;
}

std::vector<unsigned char> Communicator::exchange(const std::vector<std::vector<unsigned char>>& send,
                                                  std::vector<std::size_t>& recvOffsets) const
{
    if (int(send.size()) != size_)
        fatal("Communicator::exchange: " + std::to_string(send.size()) + " send buffers for " +
              std::to_string(size_) + " ranks");
    recvOffsets.assign(std::size_t(size_) + 1, 0);
#ifdef SWF_HAVE_MPI
    std::vector<std::int64_t> sendCounts(static_cast<std::size_t>(size_)), recvCounts(static_cast<std::size_t>(size_));
    for (int r = 0; r < size_; ++r) sendCounts[std::size_t(r)] = std::int64_t(send[std::size_t(r)].size());
    check(MPI_Alltoall(sendCounts.data(), 1, MPI_INT64_T, recvCounts.data(), 1, MPI_INT64_T, MPI_COMM_WORLD),
          "MPI_Alltoall");
    for (int r = 0; r < size_; ++r)
        recvOffsets[std::size_t(r) + 1] = recvOffsets[std::size_t(r)] + std::size_t(recvCounts[std::size_t(r)]);
    std::vector<unsigned char> recv(recvOffsets.back());
    std::vector<MPI_Request> requests;
    for (int r = 0; r < size_; ++r)
    {
        const std::size_t n = std::size_t(recvCounts[std::size_t(r)]);
        if (n == 0 || r == rank_) continue;
        requests.emplace_back();
        check(MPI_Irecv(recv.data() + recvOffsets[std::size_t(r)], mpiCount(n, "exchange"), MPI_BYTE, r, exchangeTag,
                        MPI_COMM_WORLD, &requests.back()),
              "MPI_Irecv");
    }
    for (int r = 0; r < size_; ++r)
    {
        const auto& s = send[std::size_t(r)];
        if (s.empty() || r == rank_) continue;
        requests.emplace_back();
        check(MPI_Isend(s.data(), mpiCount(s.size(), "exchange"), MPI_BYTE, r, exchangeTag, MPI_COMM_WORLD,
                        &requests.back()),
              "MPI_Isend");
    }
    const auto& self = send[std::size_t(rank_)];
    std::copy(self.begin(), self.end(), recv.begin() + std::ptrdiff_t(recvOffsets[std::size_t(rank_)]));
    if (!requests.empty())
        check(MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
    return recv;
#else
    recvOffsets[1] = send[0].size();
    return send[0];
#endif
}

void Communicator::exchangeKnown(const std::vector<int>& sendRanks, const std::vector<std::span<const unsigned char>>& send,
                                 const std::vector<int>& recvRanks, const std::vector<std::span<unsigned char>>& recv) const
{
    if (sendRanks.size() != send.size() || recvRanks.size() != recv.size())
        fatal("Communicator::exchangeKnown: ranks and buffers differ in number");
#ifdef SWF_HAVE_MPI
    std::vector<MPI_Request> requests;
    requests.reserve(send.size() + recv.size());
    for (std::size_t k = 0; k < recv.size(); ++k)
    {
        requests.emplace_back();
        check(MPI_Irecv(recv[k].data(), mpiCount(recv[k].size(), "halo"), MPI_BYTE, recvRanks[k], knownTag,
                        MPI_COMM_WORLD, &requests.back()),
              "MPI_Irecv");
    }
    for (std::size_t k = 0; k < send.size(); ++k)
    {
        requests.emplace_back();
        check(MPI_Isend(send[k].data(), mpiCount(send[k].size(), "halo"), MPI_BYTE, sendRanks[k], knownTag,
                        MPI_COMM_WORLD, &requests.back()),
              "MPI_Isend");
    }
    if (!requests.empty())
        check(MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
#else
    // One rank has no one else to talk to.
    if (!send.empty() || !recv.empty()) fatal("Communicator::exchangeKnown: messages on a single rank");
#endif
}

void Communicator::barrier() const
{
#ifdef SWF_HAVE_MPI
    check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
#endif
}

void Communicator::abort(int code) const
{
#ifdef SWF_HAVE_MPI
    MPI_Abort(MPI_COMM_WORLD, code);
#endif
    std::exit(code);
}

ParallelRun::ParallelRun(int& argc, char**& argv)
{
#ifdef SWF_HAVE_MPI
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised)
    {
        int provided = 0;
        check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
        initialisedHere_ = true;
        if (provided < MPI_THREAD_FUNNELED)
            fatal("this MPI library gives no thread support (MPI_THREAD_FUNNELED): run with OMP_NUM_THREADS=1 "
                  "or use an MPI built with threads");
    }
#endif
    world_ = Communicator::world();
}

ParallelRun::~ParallelRun()
{
#ifdef SWF_HAVE_MPI
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (initialisedHere_ && !finalised) MPI_Finalize();
#endif
}

} // namespace swf
