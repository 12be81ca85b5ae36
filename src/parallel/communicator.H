#pragma once
// The ranks of a parallel run and the messages between them: the one place that calls MPI.
//
// Built with MPI (SWF_HAVE_MPI, defined when CMake finds MPI) a Communicator wraps
// MPI_COMM_WORLD; built without, it is a single rank and every call is the identity,
// so code written against it runs unchanged in a serial build.
//
// Collectives (every rank must call them, in the same order): min, max, sum,
// allGather, exchange. Point-to-point with a pattern known on both sides: exchangeKnown.
//
// Usage:
//     int main(int argc, char** argv)
//     {
//         swf::ParallelRun run(argc, argv);          // MPI_Init_thread ... MPI_Finalize
//         const swf::Communicator& comm = run.world();
//         double dt = comm.min(localDt);
//     }

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>
#include <vector>

namespace swf {

class Communicator
{
public:
    // The world of the run: MPI_COMM_WORLD, or one rank without MPI.
    static Communicator world();

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool master() const { return rank_ == 0; }
    static bool haveMpi();            // compiled with MPI

    double min(double v) const;
    double max(double v) const;
    double sum(double v) const;
    std::int64_t min(std::int64_t v) const;
    std::int64_t max(std::int64_t v) const;
    std::int64_t sum(std::int64_t v) const;
    // Element-wise over the ranks, in place (every rank passes the same size).
    void sum(std::vector<std::int64_t>& v) const;
    void sum(std::vector<double>& v) const;        // e.g. gauges: the owning rank's value, zeros elsewhere
    void min(std::vector<double>& v) const;
    void max(std::vector<double>& v) const;

    // Every rank's bytes, concatenated in rank order; offsets (size()+1 entries) delimit them.
    std::vector<unsigned char> allGatherBytes(std::span<const unsigned char> mine,
                                              std::vector<std::size_t>* offsets = nullptr) const;

    template<class T>
    std::vector<T> allGather(std::span<const T> mine) const
    {
        static_assert(std::is_trivially_copyable_v<T>);
        const auto bytes = allGatherBytes({reinterpret_cast<const unsigned char*>(mine.data()), mine.size_bytes()});
        std::vector<T> all(bytes.size() / sizeof(T));
        if (!bytes.empty()) std::memcpy(all.data(), bytes.data(), bytes.size());
        return all;
    }
    template<class T>
    std::vector<T> allGather(const T& mine) const { return allGather(std::span<const T>(&mine, 1)); }

    // Personalised exchange: send[r] goes to rank r (send has size() entries, most empty).
    // Returns what each rank sent here, concatenated in rank order, with recvOffsets
    // (size()+1 entries). The counts travel by one MPI_Alltoall; the data only between
    // ranks that have something to say.
    std::vector<unsigned char> exchange(const std::vector<std::vector<unsigned char>>& send,
                                        std::vector<std::size_t>& recvOffsets) const;

    // Point-to-point with sizes known on both sides (a halo refresh): send[k] goes to
    // sendRanks[k], recv[k] is filled from recvRanks[k]. No collective: only the ranks named meet.
    void exchangeKnown(const std::vector<int>& sendRanks, const std::vector<std::span<const unsigned char>>& send,
                       const std::vector<int>& recvRanks, const std::vector<std::span<unsigned char>>& recv) const;

    void barrier() const;
    // Stops every rank (a fatal error seen by one rank only).
    [[noreturn]] void abort(int code) const;

private:
    int rank_ = 0, size_ = 1;
};

// MPI_Init_thread (MPI_THREAD_FUNNELED: OpenMP threads inside a rank, MPI calls from
// the master thread only) and MPI_Finalize, once per program. Without MPI it does nothing.
class ParallelRun
{
public:
    ParallelRun(int& argc, char**& argv);
    ~ParallelRun();
    ParallelRun(const ParallelRun&) = delete;
    ParallelRun& operator=(const ParallelRun&) = delete;
    const Communicator& world() const { return world_; }

private:
    Communicator world_;
    bool initialisedHere_ = false;
};

} // namespace swf
