// The processes of one render: one (rank 0, of 1) unless the program runs under an MPI launcher
// (`mpirun`, `srun`), where every rank loads the scene and the ranks share its work items.
// Integrators that render in passes use it so that N ranks take the same items, with the same
// random numbers, as one process, and rank 0 merges the results in the order one process would.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace radiant {

/// What travels between ranks with a work item.
using Bytes = std::vector<std::byte>;

/// Appends `n` values of a trivially copyable type.
template <class T>
void pack(Bytes &out, const T *values, size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    const size_t at = out.size();
    out.resize(at + sizeof(uint64_t) + n * sizeof(T));
    const uint64_t count = n;
    std::memcpy(out.data() + at, &count, sizeof count);
    if (n) std::memcpy(out.data() + at + sizeof count, values, n * sizeof(T));
}
template <class T>
void pack(Bytes &out, const std::vector<T> &values) {
    pack(out, values.data(), values.size());
}
/// Reads what `pack` appended at `at`, and moves `at` past it. Throws std::out_of_range when
/// `in` holds less than that.
template <class T>
std::vector<T> unpack(const Bytes &in, size_t &at) {
    static_assert(std::is_trivially_copyable_v<T>);
    uint64_t count = 0;
    if (at > in.size() || in.size() - at < sizeof count)
        throw std::out_of_range("a message between ranks is cut short");
    std::memcpy(&count, in.data() + at, sizeof count);
    if (count > (in.size() - at - sizeof count) / sizeof(T))
        throw std::out_of_range("a message between ranks is cut short");
    std::vector<T> values(count);
    if (count) std::memcpy(values.data(), in.data() + at + sizeof count, count * sizeof(T));
    at += sizeof count + count * sizeof(T);
    return values;
}

/// Items [0, count) of one step of a render, as they travel: rank 0 hands them out in index
/// order to whichever thread of whichever rank asks next, so faster ranks take more.
struct WorkItems {
    size_t count = 0;
    /// Rank 0, when another rank takes `item`: what that rank needs to run it. May be empty.
    std::function<void(size_t item, Bytes &input)> input;
    /// Runs `item`, on any rank and thread. On rank 0 `input` and `output` are null: the item's
    /// data is at hand there and the item writes its result in place. On another rank `input`
    /// is what `input` gave and the item writes into `output` what rank 0 needs.
    std::function<void(size_t item, const Bytes *input, Bytes *output)> run;
    /// Rank 0: the result of an item that rank `rank` ran, called from rank 0's message thread
    /// while rank 0's own threads run other items.
    std::function<void(size_t item, int rank, const Bytes &output)> result;
};

class Cluster {
public:
    virtual ~Cluster() = default;
    virtual int rank() const = 0;
    virtual int size() const = 0;
    bool is_root() const { return rank() == 0; }
    /// Runs every item (on all ranks: every rank must call it, with the same count); returns
    /// on rank 0 when all results are in, elsewhere when rank 0 has no more items to give.
    /// Called inside the caller's TBB arena, whose threads take the items.
    virtual void run(const WorkItems &items) = 0;
    /// Replaces `data` on every rank by rank 0's (all ranks must call it).
    virtual void broadcast(Bytes &data) = 0;
    /// Rank 0's `value` on every rank: how the ranks take rank 0's decisions (another pass,
    /// stop for the budget).
    bool agree(bool value);
    /// The flag that stops a render on this rank. On rank 0 it is `local` (its signal handler's
    /// flag), which a signal to any rank also sets; elsewhere it is set when rank 0 stops, so
    /// that no rank cuts an item short on its own.
    virtual const std::atomic<bool> *cancel_flag(std::atomic<bool> &local) { return &local; }
    /// Ends every rank with status 1 after rank 0 has printed `message` (the error line of the
    /// first rank to fail, "rank k: " before it when k is not 0). Returns only in a process of
    /// one rank or after `finish`, where the caller reports the error itself.
    virtual void fail([[maybe_unused]] const std::string &message) {}
    /// Waits until every rank has reached it (rank 0 then writes the image), and leaves MPI.
    virtual void finish() {}
    /// Bytes this rank has sent to other ranks so far.
    virtual uint64_t bytes_sent() const { return 0; }
    /// Items this rank has run in `run` so far.
    virtual uint64_t items_run() const = 0;
};

/// This process's ranks: a single one unless `start_cluster` found an MPI launcher.
Cluster &cluster();

/// Whether the environment is an MPI launcher's (Open MPI's mpirun, PMI or PMIx under srun).
bool launched_by_mpi();

/// Joins the launcher's ranks (loading libradiant-mpi.so, so that a plain run maps no MPI
/// library); a single process when not `launched_by_mpi`. Throws Error when radiant was built
/// without MPI and the launcher started more than one process. Call once, before `cluster`.
void start_cluster();

} // namespace radiant
