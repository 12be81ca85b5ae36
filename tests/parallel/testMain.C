// GoogleTest under MPI: every rank runs every test; rank 0 prints the usual report,
// the other ranks only their failures, prefixed with the rank; the exit status is
// the same on every rank (failed anywhere = failed).

#include <gtest/gtest.h>

#include <cstdio>

#include "communicator.H"

namespace {

class RankFailurePrinter : public ::testing::EmptyTestEventListener
{
public:
    explicit RankFailurePrinter(int rank) : rank_(rank) {}
    void OnTestPartResult(const ::testing::TestPartResult& r) override
    {
        if (!r.failed()) return;
        std::printf("[rank %d] %s:%d: Failure\n%s\n", rank_, r.file_name() ? r.file_name() : "?", r.line_number(),
                    r.summary());
        std::fflush(stdout);
    }

private:
    int rank_;
};

} // namespace

int main(int argc, char** argv)
{
    swf::ParallelRun run(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    const swf::Communicator& comm = run.world();
    if (comm.master())
        std::printf("%d rank%s (%s)\n", comm.size(), comm.size() == 1 ? "" : "s",
                    swf::Communicator::haveMpi() ? "MPI" : "built without MPI");
    else
    {
        auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
        delete listeners.Release(listeners.default_result_printer());
        listeners.Append(new RankFailurePrinter(comm.rank()));
    }
    const int failed = RUN_ALL_TESTS() != 0 ? 1 : 0;
    const bool anyFailed = comm.max(std::int64_t(failed)) != 0;
    if (comm.master() && anyFailed && !failed) std::printf("FAILED on another rank (see [rank N] above)\n");
    return anyFailed ? 1 : 0;
}
