// The ranks of a render in one process (no MPI launcher): rank 0 of 1, every work item run
// once, in place; and the packing that items travel in between ranks. The distributed render
// itself is tested under mpirun by tests/mpi/test_mpi.sh.
#include "common.h"
#include "radiant/cluster.h"

#include <gtest/gtest.h>

#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>
#include <cstdlib>

using namespace radiant;

TEST(Cluster, OneProcessIsRankZeroOfOne) {
    ASSERT_FALSE(launched_by_mpi());
    start_cluster();
    Cluster &c = cluster();
    EXPECT_EQ(c.rank(), 0);
    EXPECT_EQ(c.size(), 1);
    EXPECT_TRUE(c.is_root());
    EXPECT_TRUE(c.agree(true));
    EXPECT_FALSE(c.agree(false));
    Bytes data{std::byte(7)};
    c.broadcast(data);
    EXPECT_EQ(data, Bytes{std::byte(7)});
    std::atomic<bool> flag{false};
    EXPECT_EQ(c.cancel_flag(flag), &flag);
}

TEST(Cluster, SeesTheLaunchersOfOpenMpiAndSlurm) {
    for (const char *name : {"OMPI_COMM_WORLD_SIZE", "PMI_RANK", "PMIX_RANK"}) {
        setenv(name, "1", 1);
        EXPECT_TRUE(launched_by_mpi()) << name;
        unsetenv(name);
    }
    EXPECT_FALSE(launched_by_mpi());
}

TEST(Cluster, EveryItemRunsOnceInPlace) {
    std::vector<std::atomic<int>> runs(1000);
    WorkItems items;
    items.count = runs.size();
    items.run = [&](size_t i, const Bytes *in, Bytes *out) {
        EXPECT_EQ(in, nullptr);
        EXPECT_EQ(out, nullptr);
        ++runs[i];
    };
    const uint64_t before = cluster().items_run();
    tbb::task_arena(2).execute([&] { cluster().run(items); });
    for (const auto &r : runs) EXPECT_EQ(r.load(), 1);
    EXPECT_EQ(cluster().items_run() - before, runs.size());
}

TEST(Cluster, PackedValuesComeBackInOrder) {
    Bytes b;
    const double d[3] = {1.5, -0.0, 1e300};
    pack(b, d, 3);
    pack(b, std::vector<uint64_t>{});
    pack(b, std::vector<uint16_t>{9, 8});
    size_t at = 0;
    std::vector<double> back = unpack<double>(b, at);
    ASSERT_EQ(back.size(), 3u);
    EXPECT_EQ(back[2], 1e300);
    EXPECT_TRUE(std::signbit(back[1]));
    EXPECT_TRUE(unpack<uint64_t>(b, at).empty());
    EXPECT_EQ(unpack<uint16_t>(b, at), (std::vector<uint16_t>{9, 8}));
    EXPECT_EQ(at, b.size());
}

TEST(Cluster, SrunWithoutAnMpiPluginIsRefused) {
    // Slurm's srun sets SLURM_STEP_NUM_TASKS for every task, and PMI variables only with an
    // MPI plugin; without one, N copies would each render the whole image.
    auto r = test::run_radiant(
        "render " +
            test::write_temp("srun.xml", test::scene_xml("<shape type=\"sphere\"/>", 2, 1)) +
            " -o " + test::write_temp("srun.exr", ""),
        "SLURM_STEP_NUM_TASKS=4 ");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("srun started its tasks without an MPI plugin"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("(launched as 4 processes)"), std::string::npos) << r.output;
}
