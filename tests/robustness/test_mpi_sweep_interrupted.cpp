// Distributed sweeps broken mid-sweep (docs/cluster.md), on a tiny sweep (mpi_sweep_support.h:
// 5 km/h and two seeds at 40, 70 and 100 km/h, 7 cases of 1–10 s): a rank killed (SIGKILL), and a rank that stops answering (SIGSTOP,
// --rank-timeout 5). Each time the job must end by itself, non-zero, within a bound, and the
// same command run again must finish the sweep — without running again the cases that had
// finished — and write what --jobs 2 writes, byte for byte.
#include "mpi_sweep_support.h"

#include <functional>

using namespace trackbed::robustness;
using namespace trackbed::robustness::mpi_sweep;

namespace {

class MpiSweepInterrupted : public ::testing::Test {
protected:
    static void SetUpTestSuite() { ref_ = new Reference(runReference("mpi-sweep-interrupted", sweepOf("5,40,70,100"))); }
    static void TearDownTestSuite() { delete ref_; }
    static Reference* ref_;

    // Starts the MPI sweep into `out`, waits until a case has finished and another is being
    // written, sends `signal` to rank 1 and waits for the job to end (at most `limit`).
    void breakMidSweep(const std::string& out, const std::string& extra, int signal, std::chrono::seconds limit,
                       const std::string& errFile) {
        const pid_t launcher = spawnMpi(ref_->args(out, extra), errFile);
        ASSERT_GT(launcher, 0);
        int status = 0;
        const Clock::time_point giveUp = Clock::now() + std::chrono::seconds(120);
        // Polling every 20 ms: short against one case (about a second here).
        while (finishedCases(out, ref_->ids).empty() || !anyPartial(out)) {
            ASSERT_EQ(waitpid(launcher, &status, WNOHANG), 0) << "the job ended first:\n" << readText(errFile);
            ASSERT_LT(Clock::now(), giveUp) << "no case finished within 120 s";
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        const pid_t rank1 = rankPid(launcher, 1);
        ASSERT_GT(rank1, 0) << "rank 1 not found";
        ASSERT_LT(finishedCases(out, ref_->ids).size(), ref_->ids.size()) << "the sweep ended before it was broken";
        ASSERT_EQ(kill(rank1, signal), 0);
        const Clock::time_point broken = Clock::now();
        pid_t ended = 0;
        while ((ended = waitpid(launcher, &status, WNOHANG)) == 0 && Clock::now() - broken < limit)
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (ended == 0) {
            kill(-launcher, SIGKILL);
            kill(rank1, SIGKILL);
            waitpid(launcher, &status, 0);
            FAIL() << "the job did not end within " << limit.count() << " s of rank 1 being broken";
        }
        std::printf("job ended %.1f s after rank 1 was broken\n",
                    std::chrono::duration<double>(Clock::now() - broken).count());
        EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a broken job reported success";
        brokenAt_ = finishedCases(out, ref_->ids);
        EXPECT_LT(brokenAt_.size(), ref_->ids.size()) << "every case finished: the job was not broken mid-sweep";
    }

    // The same command again: it finishes, reuses what had finished, equals --jobs 2.
    void rerunToCompletion(const std::string& out, const std::string& extra) {
        const Outcome again = runMpi(ref_->args(out, extra), out + ".rerun.err");
        ASSERT_EQ(again.exitCode, 0) << again.err;
        const auto after = finishedCases(out, ref_->ids);
        EXPECT_EQ(after.size(), ref_->ids.size());
        for (const auto& [id, mtime] : brokenAt_) EXPECT_EQ(after.at(id), mtime) << id << " was run again";
        expectSameAsJobs2(*ref_, out);
    }

    std::map<std::string, fs::file_time_type> brokenAt_;
};

Reference* MpiSweepInterrupted::ref_ = nullptr;

} // namespace

TEST_F(MpiSweepInterrupted, KilledRankEndsTheJobAndTheRerunFinishesTheSweep) {
    const std::string out = ref_->dir + "/killed";
    // mpirun ends the job when a rank dies; 60 s is far beyond its reaction (under a second).
    breakMidSweep(out, "", SIGKILL, std::chrono::seconds(60), ref_->dir + "/killed.err");
    if (HasFatalFailure()) return;
    const std::string err = readText(ref_->dir + "/killed.err");
    EXPECT_NE(err.find("rank 1"), std::string::npos) << err;
    EXPECT_NE(err.find("signal 9"), std::string::npos) << err;
    rerunToCompletion(out, "");
}

TEST_F(MpiSweepInterrupted, SilentRankEndsTheJobAfterTheRankTimeoutAndTheRerunFinishesTheSweep) {
    const std::string out = ref_->dir + "/stopped";
    // Rank 1 is silent from the SIGSTOP on; rank 0 gives up 5 s after its last heartbeat
    // (sent every 2 s), so 5–7 s later. 60 s allows for a loaded machine.
    breakMidSweep(out, "--rank-timeout 5", SIGSTOP, std::chrono::seconds(60), ref_->dir + "/stopped.err");
    if (HasFatalFailure()) return;
    const std::string err = readText(ref_->dir + "/stopped.err");
    EXPECT_NE(err.find("rank 1 has not answered for 5 s (--rank-timeout)"), std::string::npos) << err;
    EXPECT_NE(err.find("run the same command again to finish the sweep"), std::string::npos) << err;
    rerunToCompletion(out, "--rank-timeout 5");
}
