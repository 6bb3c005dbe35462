// The ranks of an MPI launch (libradiant-mpi.so, loaded by start_cluster only under a launcher).
// One message thread per rank makes every MPI call, without ever blocking in one, so that it
// also keeps the heartbeat: rank 0 hears from every rank, and every rank from rank 0, at least
// once a second, and a rank silent for longer than the timeout (stopped, hung) ends the job.
#include "radiant/cluster.h"
#include "radiant/logging.h"

#include <mpi.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

namespace radiant {
namespace {

enum Tag : int {
    Heartbeat = 1,
    Request,
    Item,
    Result,
    Broadcast,
    Cancel,
    Interrupt,
    Failure,
    Done
};

constexpr uint64_t NoItem = ~uint64_t(0);

double seconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

/// A message header of 64-bit fields, then the payload.
Bytes message(std::initializer_list<uint64_t> header, const Bytes &payload = {}) {
    const size_t head = header.size() * 8;
    Bytes out(head + payload.size());
    std::memcpy(out.data(), header.begin(), head);
    if (!payload.empty()) std::memcpy(out.data() + head, payload.data(), payload.size());
    return out;
}
uint64_t field(const Bytes &m, int k) {
    uint64_t v = 0;
    std::memcpy(&v, m.data() + 8 * k, 8);
    return v;
}
Bytes payload(const Bytes &m, int fields) {
    return Bytes(m.begin() + 8 * fields, m.end());
}

class MpiCluster final : public Cluster {
public:
    MpiCluster() {
        int provided = 0;
        MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
        MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
        MPI_Comm_size(MPI_COMM_WORLD, &m_size);
        if (const char *t = std::getenv("RADIANT_MPI_TIMEOUT")) m_timeout = std::atof(t);
        // Rank 0 waits the timeout for a silent rank; the others wait longer for rank 0, by
        // rank, so that when rank 0 stops, one rank reports it before the job ends.
        if (m_rank > 0) m_timeout += std::min(3.0 * (m_rank - 1), 10.0);
        m_last_seen.assign(m_size, seconds());
        m_taken.assign(m_size, 0);
        m_done_from.assign(m_size, false);
        m_thread = std::thread([this] { loop(); });
    }
    ~MpiCluster() override { finish(); }

    int rank() const override { return m_rank; }
    int size() const override { return m_size; }
    uint64_t bytes_sent() const override { return m_sent; }
    uint64_t items_run() const override { return m_items_run; }

    void run(const WorkItems &items) override {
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
            each_thread([&] {
                while (std::optional<size_t> i = take(0)) {
                    items.run(*i, nullptr, nullptr);
                    ++m_items_run;
                }
            });
            std::unique_lock lock(m_mutex);
            m_changed.wait(lock, [&] { return m_out == 0; });
            m_items = nullptr;
            return;
        }
        each_thread([&] {
            for (uint64_t ticket = ask(batch);;) {
                auto [item, input] = collect(ticket);
                if (item == NoItem) break;
                // The next item travels while this one runs.
                ticket = ask(batch);
                Bytes output;
                items.run(item, &input, &output);
                ++m_items_run;
                send(0, Result, message({batch, item}, output));
            }
        });
    }

    void broadcast(Bytes &data) override {
        if (m_rank == 0) {
            for (int r = 1; r < m_size; ++r) send(r, Broadcast, data);
            return;
        }
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return !m_broadcasts.empty(); });
        data = std::move(m_broadcasts.front());
        m_broadcasts.pop_front();
    }

    const std::atomic<bool> *cancel_flag(std::atomic<bool> &local) override {
        m_local_flag = &local;
        return m_rank == 0 ? &local : &m_cancel;
    }

    void fail(const std::string &text) override {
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

    void finish() override {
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

private:
    struct Outgoing {
        int dest, tag;
        Bytes data;
        MPI_Request request = MPI_REQUEST_NULL;
    };

    void send(int dest, int tag, Bytes data) {
        {
            std::lock_guard lock(m_mutex);
            m_sent += data.size();
            m_outbox.push_back({dest, tag, std::move(data)});
        }
        m_wake.notify_all();
    }

    /// Rank 0: the next item for rank `rank` (0: its own threads), none when all are given
    /// out or the render is cancelled. With m_mutex held by the caller when `locked`.
    std::optional<size_t> take_locked(int rank) {
        const bool cancelled = m_local_flag && m_local_flag->load();
        if (!m_items || cancelled || m_next >= m_items->count) return std::nullopt;
        ++m_taken[rank];
        return m_next++;
    }
    std::optional<size_t> take(int rank) {
        std::lock_guard lock(m_mutex);
        return take_locked(rank);
    }

    /// Another rank: asks rank 0 for an item of `batch`; returns the ticket that `collect`
    /// takes. Replies come in the order asked.
    uint64_t ask(uint64_t batch) {
        std::unique_lock lock(m_mutex);
        const uint64_t ticket = m_requests++;
        m_sent += 8;
        m_outbox.push_back({0, Request, message({batch})});
        m_wake.notify_all();
        return ticket;
    }
    /// The item (NoItem when none is left) and its input that rank 0 gave for `ticket`.
    std::pair<uint64_t, Bytes> collect(uint64_t ticket) {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_replied > ticket; });
        auto reply = std::move(m_replies.at(ticket));
        m_replies.erase(ticket);
        return reply;
    }

    std::string taken_list() const {
        std::string s;
        for (int r = 0; r < m_size; ++r) s += (r ? ", " : "") + std::to_string(m_taken[r]);
        return s;
    }

    [[noreturn]] void abort_job(const std::string &line) {
        std::fprintf(stderr, "radiant: error: %s\n", line.c_str());
        std::fflush(stderr);
        MPI_Abort(MPI_COMM_WORLD, 1);
        std::_Exit(1);
    }

    /// Rank 0, with m_mutex held: serves the requests of the current batch (those of a later
    /// one, sent by a rank that got ahead, wait for it).
    void serve_requests() {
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

    void handle(int from, int tag, Bytes &&m) {
        std::unique_lock lock(m_mutex);
        switch (tag) {
        case Request:
            m_pending.emplace_back(from, field(m, 0));
            break;
        case Item:
            m_replies[m_replied++] = {field(m, 1), payload(m, 2)};
            m_changed.notify_all();
            break;
        case Result: {
            const WorkItems *items = m_items;
            lock.unlock();
            items->result(size_t(field(m, 1)), from, payload(m, 2));
            lock.lock();
            --m_out;
            m_changed.notify_all();
            break;
        }
        case Broadcast:
            m_broadcasts.push_back(std::move(m));
            m_changed.notify_all();
            break;
        case Cancel:
            m_cancel = true;
            break;
        case Interrupt:
            if (m_local_flag) m_local_flag->store(true);
            break;
        case Failure:
            lock.unlock();
            abort_job(fmt::format("rank {}: {}", from,
                                  std::string(reinterpret_cast<const char *>(m.data()), m.size())));
        case Done:
            m_done_from[from] = true;
            if (m.size() >= 8) m_others_sent += field(m, 0);
            break;
        }
    }

    /// Receives every message that has arrived, without blocking on a stopped sender.
    bool receive() {
        bool any = false;
        for (;;) {
            int flag = 0;
            MPI_Message msg;
            MPI_Status status;
            MPI_Improbe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &msg, &status);
            if (!flag) return any;
            any = true;
            int count = 0;
            MPI_Get_count(&status, MPI_BYTE, &count);
            Bytes data(static_cast<size_t>(count));
            MPI_Request req;
            MPI_Imrecv(data.data(), count, MPI_BYTE, &msg, &req);
            for (int done = 0; !done;) {
                MPI_Test(&req, &done, MPI_STATUS_IGNORE);
                if (!done) check_heartbeats();
            }
            m_last_seen[status.MPI_SOURCE] = seconds();
            if (status.MPI_TAG != Heartbeat)
                handle(status.MPI_SOURCE, status.MPI_TAG, std::move(data));
        }
    }

    void check_heartbeats() {
        const double now = seconds();
        // This rank was itself stopped (SIGSTOP, then SIGCONT as the job ends) or starved for
        // seconds: its own silence is no sign that the others stopped.
        if (now - m_last_check > 2) m_last_seen.assign(m_size, now);
        m_last_check = now;
        for (int r = 0; r < m_size; ++r) {
            if (r == m_rank || (m_rank != 0 && r != 0)) continue;
            if (now - m_last_seen[r] > m_timeout)
                abort_job(fmt::format("rank {} stopped responding (no message for {:.0f} s); "
                                      "ending the render",
                                      r, now - m_last_seen[r]));
        }
    }

    void loop() {
        double last_beat = 0, failed_at = 0;
        bool cancel_sent = false, interrupt_sent = false;
        std::list<Outgoing> in_flight;
        for (;;) {
            std::deque<Outgoing> out;
            std::string failure;
            bool finished = false;
            {
                std::unique_lock lock(m_mutex);
                if (m_rank == 0) serve_requests();
                out.swap(m_outbox);
                failure = m_failure;
                finished =
                    std::all_of(m_done_from.begin(), m_done_from.end(), [](bool b) { return b; });
            }
            if (!failure.empty()) {
                if (m_rank == 0) abort_job(failure);
                if (failed_at == 0) {
                    failed_at = seconds();
                    out.push_back({0, Failure,
                                   Bytes(reinterpret_cast<const std::byte *>(failure.data()),
                                         reinterpret_cast<const std::byte *>(failure.data()) +
                                             failure.size())});
                } else if (seconds() - failed_at > 5) {
                    abort_job(failure); // rank 0 did not end the job: it may be gone
                }
            }
            const double now = seconds();
            if (now - last_beat >= 1) {
                last_beat = now;
                for (int r = 0; r < m_size; ++r)
                    if (r != m_rank && (m_rank == 0 || r == 0)) out.push_back({r, Heartbeat, {}});
            }
            const bool flagged = m_local_flag && m_local_flag->load();
            if (flagged && m_rank == 0 && !cancel_sent) {
                cancel_sent = true;
                for (int r = 1; r < m_size; ++r) out.push_back({r, Cancel, {}});
            }
            if (flagged && m_rank != 0 && !interrupt_sent) {
                interrupt_sent = true;
                out.push_back({0, Interrupt, {}});
            }
            for (Outgoing &o : out) {
                in_flight.push_back(std::move(o));
                Outgoing &f = in_flight.back();
                MPI_Isend(f.data.data(), int(f.data.size()), MPI_BYTE, f.dest, f.tag,
                          MPI_COMM_WORLD, &f.request);
            }
            for (auto it = in_flight.begin(); it != in_flight.end();) {
                int done = 0;
                MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
                it = done ? in_flight.erase(it) : std::next(it);
            }
            const bool any = receive();
            check_heartbeats();
            if (finished && m_rank == 0 && !m_acked) {
                // Every rank has finished: tell them, then end once the messages are out.
                m_acked = true;
                for (int r = 1; r < m_size; ++r) send(r, Done, {});
                continue;
            }
            if (((m_rank == 0 && m_acked) || (m_rank != 0 && m_done_from[0])) &&
                in_flight.empty() && m_outbox.empty()) {
                std::lock_guard lock(m_mutex);
                m_finished = true;
                m_changed.notify_all();
                return;
            }
            if (!any && out.empty()) {
                std::unique_lock lock(m_mutex);
                // Work items in flight: answer within a fraction of an item's time.
                if (m_running > 0)
                    m_wake.wait_for(lock, std::chrono::microseconds(250));
                else
                    m_wake.wait_for(lock, std::chrono::milliseconds(1));
            }
        }
    }

    int m_rank = 0, m_size = 1;
    double m_timeout = 10, m_last_check = seconds();
    std::thread m_thread;
    std::mutex m_mutex;
    /// m_wake: work for the message thread; m_changed: news for the waiting callers.
    std::condition_variable m_wake, m_changed;
    std::deque<Outgoing> m_outbox;
    std::vector<double> m_last_seen;
    std::atomic<uint64_t> m_sent{0}, m_items_run{0};
    uint64_t m_others_sent = 0;
    /// Calls of `run` in progress on this rank.
    std::atomic<int> m_running{0};
    // Rank 0's current batch of items.
    const WorkItems *m_items = nullptr;
    uint64_t m_batch = 0, m_batch_count = 0;
    size_t m_next = 0, m_out = 0;
    std::vector<uint64_t> m_taken;
    std::list<std::pair<int, uint64_t>> m_pending;
    // Another rank's requests and their replies, by ticket.
    uint64_t m_requests = 0, m_replied = 0;
    std::map<uint64_t, std::pair<uint64_t, Bytes>> m_replies;
    std::deque<Bytes> m_broadcasts;
    std::atomic<bool> m_cancel{false};
    std::atomic<bool> *m_local_flag = nullptr;
    std::string m_failure;
    std::vector<bool> m_done_from;
    bool m_acked = false, m_finished = false;
};

} // namespace
} // namespace radiant

extern "C" __attribute__((visibility("default"))) radiant::Cluster *radiant_mpi_cluster() {
    return new radiant::MpiCluster();
}
