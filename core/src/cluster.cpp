#include "radiant/cluster.h"
#include "radiant/error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <memory>

namespace fs = std::filesystem;

namespace radiant {

bool Cluster::agree(bool value) {
    if (size() == 1) return value;
    Bytes data(1, std::byte(value));
    broadcast(data);
    return data.at(0) != std::byte(0);
}

namespace {

/// One process: the items over its threads, each in place.
class LocalCluster final : public Cluster {
public:
    int rank() const override { return 0; }
    int size() const override { return 1; }
    void run(const WorkItems &items) override {
        tbb::parallel_for(
            tbb::blocked_range<size_t>(0, items.count, 1),
            [&](const tbb::blocked_range<size_t> &r) {
                for (size_t i = r.begin(); i != r.end(); ++i) items.run(i, nullptr, nullptr);
            },
            tbb::simple_partitioner());
        m_items += items.count;
    }
    void broadcast(Bytes &) override {}
    uint64_t items_run() const override { return m_items; }

private:
    std::atomic<uint64_t> m_items{0};
};

std::unique_ptr<Cluster> &instance() {
    static std::unique_ptr<Cluster> c;
    return c;
}

/// The launcher's process count, 0 when the environment names none.
int launcher_size() {
    for (const char *name :
         {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "SLURM_STEP_NUM_TASKS"})
        if (const char *v = std::getenv(name)) return std::atoi(v);
    return 0;
}

} // namespace

bool launched_by_mpi() {
    for (const char *name : {"OMPI_COMM_WORLD_SIZE", "PMI_RANK", "PMIX_RANK"})
        if (std::getenv(name)) return true;
    return false;
}

void start_cluster() {
    std::unique_ptr<Cluster> &c = instance();
    if (c) return;
    // One process, unless the launcher started several that it did not connect: each would
    // render the whole image to the same file.
    auto alone = [&](const char *several) {
        if (launcher_size() > 1) fail("{} (launched as {} processes)", several, launcher_size());
        c = std::make_unique<LocalCluster>();
    };
    if (!launched_by_mpi())
        return alone("srun started its tasks without an MPI plugin, so each would render the "
                     "whole image: run srun --mpi=pmix (or pmi2)");
    Dl_info info{};
    dladdr(reinterpret_cast<void *>(&start_cluster), &info);
    fs::path file =
        fs::path(info.dli_fname ? info.dli_fname : "").parent_path() / "libradiant-mpi.so";
    if (!fs::exists(file))
        return alone("radiant was built without MPI (RADIANT_MPI=OFF), so each MPI process would "
                     "render the whole image");
    // RTLD_GLOBAL: Open MPI loads its own components, which look for libmpi's symbols.
    void *handle = dlopen(file.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!handle) fail("cannot load the MPI module '{}': {}", file.string(), dlerror());
    auto entry = reinterpret_cast<Cluster *(*)()>(dlsym(handle, "radiant_mpi_cluster"));
    if (!entry) fail("'{}' is not radiant's MPI module", file.string());
    c.reset(entry());
}

Cluster &cluster() {
    std::unique_ptr<Cluster> &c = instance();
    if (!c) c = std::make_unique<LocalCluster>();
    return *c;
}

} // namespace radiant
