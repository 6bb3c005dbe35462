// The callers' side of the MPI ranks (see mpi_cluster.h): rank 0 hands out work items, in index
// order, to its own threads and to the other ranks' requests; the others ask for items, one
// ahead of the one they run, and send back results.
#include "mpi_cluster.h"
#include "radiant/logging.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace radiant::mpi {

MpiCluster::MpiCluster() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_size);
    // The message thread is not the thread that initialised MPI.
    if (provided < MPI_THREAD_SERIALIZED) {
        if (m_rank == 0)
            std::fprintf(stderr, "radiant: error: this MPI library gives no thread support "
                                 "(MPI_THREAD_SERIALIZED), which radiant needs\n");
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
    if (const char *t = std::getenv("RADIANT_MPI_TIMEOUT"); t && std::atof(t) > 0)
        m_timeout = std::atof(t);
    // A test hook: small fragments, so that the tests join long messages from many pieces.
    if (const char *f = std::getenv("RADIANT_TEST_MPI_FRAGMENT"); f && std::atoll(f) > 0)
        m_fragment = size_t(std::atoll(f));
    // Rank 0 waits the timeout for a silent rank; the others wait longer for rank 0, by
    // rank, so that when rank 0 stops, one rank reports it before the job ends.
    if (m_rank > 0) m_timeout += std::min(3.0 * (m_rank - 1), 10.0);
    m_last_seen.assign(m_size, seconds());
    m_taken.assign(m_size, 0);
    m_done_from.assign(m_size, false);
    m_thread = std::thread([this] { loop(); });
}

void MpiCluster::run(const WorkItems &items) {
    const uint64_t batch = ++m_batch_count;
    ++m_running;
    struct Leave {
        std::atomic<int> &n;
        ~Leave() { --n; }
    } leave{m_running};
    const int threads = tbb::this_task_arena::max_concurrency();
    auto each_thread = [&](auto &&body) {
        tbb::parallel_for(
            tbb::blocked_range<int>(0, threads, 1),
            [&](const tbb::blocked_range<int> &r) {
                for (int k = r.begin(); k != r.end(); ++k) body();
            },
            tbb::simple_partitioner());
    };
    if (m_rank == 0) {
        {
            std::lock_guard lock(m_mutex);
            m_items = &items, m_batch = batch, m_next = 0, m_out = 0;
        }
        m_wake.notify_all();
        try {
            each_thread([&] {
                while (std::optional<size_t> i = take(0)) {
                    run_item(items, *i, nullptr, nullptr);
                    ++m_items_run;
                }
            });
        } catch (...) {
            // The caller ends the job; no result may reach `items` once it is gone.
            std::unique_lock lock(m_mutex);
            m_items = nullptr;
            m_changed.wait(lock, [&] { return m_in_result == 0; });
            throw;
        }
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_out == 0; });
        m_items = nullptr;
        return;
    }
    each_thread([&] {
        for (uint64_t ticket = ask(batch); !m_abandon;) {
            auto [item, input] = collect(ticket);
            if (item == NoItem) break;
            // The next item travels while this one runs.
            ticket = ask(batch);
            Bytes output;
            run_item(items, item, &input, &output);
            ++m_items_run;
            send(0, Result, message({batch, item}, output));
        }
    });
}

void MpiCluster::run_item(const WorkItems &items, size_t item, const Bytes *input, Bytes *output) {
    try {
        items.run(item, input, output);
    } catch (...) {
        // This rank's other threads stop taking items, so the error ends the job now rather
        // than after the batch.
        m_abandon = true;
        throw;
    }
}

void MpiCluster::broadcast(Bytes &data) {
    if (m_rank == 0) {
        for (int r = 1; r < m_size; ++r) send(r, Broadcast, data);
        return;
    }
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [&] { return !m_broadcasts.empty(); });
    data = std::move(m_broadcasts.front());
    m_broadcasts.pop_front();
}

const std::atomic<bool> *MpiCluster::cancel_flag(std::atomic<bool> &local) {
    m_local_flag = &local;
    return m_rank == 0 ? &local : &m_cancel;
}

void MpiCluster::fail(const std::string &text) {
    // After finish the ranks have parted: this one reports its own error.
    if (!m_thread.joinable()) return;
    {
        std::lock_guard lock(m_mutex);
        if (m_failure.empty()) m_failure = text.empty() ? "failed" : text;
    }
    m_wake.notify_all();
    // The message thread prints (rank 0) or reports (another rank) and ends the job.
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
}

void MpiCluster::finish() {
    if (!m_thread.joinable()) return;
    if (m_rank != 0) send(0, Done, message({m_sent + 8}));
    {
        std::unique_lock lock(m_mutex);
        m_done_from[m_rank] = true;
        m_wake.notify_all();
        m_changed.wait(lock, [&] { return m_finished; });
    }
    m_thread.join();
    if (m_rank == 0 && m_size > 1)
        info("mpi: {} ranks; work items taken by rank: {}; {:.3g} MB sent by rank 0, {:.3g} "
             "MB by the others",
             m_size, taken_list(), double(m_sent) / 1e6, double(m_others_sent) / 1e6);
    MPI_Finalize();
}

void MpiCluster::send(int dest, int tag, Bytes data) {
    {
        std::lock_guard lock(m_mutex);
        m_sent += data.size();
        m_outbox.push_back({dest, tag, std::move(data)});
    }
    m_wake.notify_all();
}

std::optional<size_t> MpiCluster::take_locked(int rank) {
    // An interrupt does not stop the hand-out: items check it themselves, and an item that
    // cannot stop (a photon chunk of an SPPM pass) must run for the pass to be whole.
    if (!m_items || m_abandon || m_next >= m_items->count) return std::nullopt;
    ++m_taken[rank];
    return m_next++;
}

std::optional<size_t> MpiCluster::take(int rank) {
    std::lock_guard lock(m_mutex);
    return take_locked(rank);
}

uint64_t MpiCluster::ask(uint64_t batch) {
    std::unique_lock lock(m_mutex);
    const uint64_t ticket = m_requests++;
    m_sent += 8;
    m_outbox.push_back({0, Request, message({batch})});
    m_wake.notify_all();
    return ticket;
}

std::pair<uint64_t, Bytes> MpiCluster::collect(uint64_t ticket) {
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [&] { return m_replied > ticket; });
    auto reply = std::move(m_replies.at(ticket));
    m_replies.erase(ticket);
    return reply;
}

void MpiCluster::serve_requests() {
    for (auto it = m_pending.begin(); it != m_pending.end();) {
        const auto [from, batch] = *it;
        if (batch > m_batch) {
            ++it;
            continue;
        }
        std::optional<size_t> i = batch == m_batch ? take_locked(from) : std::nullopt;
        Bytes input;
        if (i) {
            ++m_out;
            if (m_items->input) m_items->input(*i, input);
        }
        Bytes reply = message({batch, i ? uint64_t(*i) : NoItem}, input);
        m_sent += reply.size();
        m_outbox.push_back({from, Item, std::move(reply)});
        it = m_pending.erase(it);
    }
}

std::string MpiCluster::taken_list() const {
    std::string s;
    for (int r = 0; r < m_size; ++r) s += (r ? ", " : "") + std::to_string(m_taken[r]);
    return s;
}

} // namespace radiant::mpi

extern "C" __attribute__((visibility("default"))) radiant::Cluster *radiant_mpi_cluster() {
    return new radiant::mpi::MpiCluster();
}
