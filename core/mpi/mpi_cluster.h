// The ranks of an MPI launch (libradiant-mpi.so, loaded by start_cluster only under a launcher).
// One message thread per rank makes every MPI call, without ever blocking in one, so that it
// also keeps the heartbeat: rank 0 hears from every rank, and every rank from rank 0, at least
// once a second, and a rank silent for longer than the timeout (stopped, hung) ends the job.
// mpi_cluster.cpp hands out the work items; mpi_messages.cpp is the message thread.
#pragma once

#include "radiant/cluster.h"

#include <mpi.h>

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace radiant::mpi {

enum Tag : int {
    Heartbeat = 1,
    Request,
    Item,
    Result,
    Broadcast,
    Cancel,
    Interrupt,
    Failure,
    Done,
    /// A piece of a message longer than a fragment; its last piece carries the message's tag.
    Fragment
};

/// The reply to a request when no item is left.
constexpr uint64_t NoItem = ~uint64_t(0);

inline double seconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

/// A message: a header of 64-bit fields, then the payload.
inline Bytes message(std::initializer_list<uint64_t> header, const Bytes &payload = {}) {
    const size_t head = header.size() * 8;
    Bytes out(head + payload.size());
    std::memcpy(out.data(), header.begin(), head);
    if (!payload.empty()) std::memcpy(out.data() + head, payload.data(), payload.size());
    return out;
}
/// Header field `k` of a message.
inline uint64_t field(const Bytes &m, int k) {
    uint64_t v = 0;
    std::memcpy(&v, m.data() + 8 * k, 8);
    return v;
}
/// What follows `fields` header fields.
inline Bytes payload(const Bytes &m, int fields) {
    return Bytes(m.begin() + 8 * fields, m.end());
}

class MpiCluster final : public Cluster {
public:
    MpiCluster();
    ~MpiCluster() override { finish(); }

    int rank() const override { return m_rank; }
    int size() const override { return m_size; }
    uint64_t bytes_sent() const override { return m_sent; }
    uint64_t items_run() const override { return m_items_run; }
    void run(const WorkItems &items) override;
    void broadcast(Bytes &data) override;
    const std::atomic<bool> *cancel_flag(std::atomic<bool> &local) override;
    void fail(const std::string &text) override;
    void finish() override;

private:
    struct Outgoing {
        int dest, tag;
        Bytes data;
        /// One per fragment.
        std::vector<MPI_Request> requests = {};
    };
    /// The message being received.
    struct Incoming {
        MPI_Request request = MPI_REQUEST_NULL;
        int source = 0, tag = 0;
        Bytes data;
        double started = 0;
    };

    // The callers' side (mpi_cluster.cpp).
    /// Queues a message for the message thread to send.
    void send(int dest, int tag, Bytes data);
    /// Rank 0, with m_mutex held: the next item for rank `rank` (0: its own threads), none
    /// when all are given out or an item here threw.
    std::optional<size_t> take_locked(int rank);
    std::optional<size_t> take(int rank);
    /// Runs an item; an exception sets m_abandon before it goes on.
    void run_item(const WorkItems &items, size_t item, const Bytes *input, Bytes *output);
    /// Another rank: asks rank 0 for an item of `batch`; returns the ticket that `collect`
    /// takes. Replies come in the order asked.
    uint64_t ask(uint64_t batch);
    /// The item (NoItem when none is left) and its input that rank 0 gave for `ticket`.
    std::pair<uint64_t, Bytes> collect(uint64_t ticket);
    /// Rank 0, with m_mutex held: serves the requests of the current batch (those of a later
    /// one, sent by a rank that got ahead, wait for it).
    void serve_requests();
    std::string taken_list() const;

    // The message thread (mpi_messages.cpp).
    void loop();
    void run_loop();
    /// Posts the sends of a message, in fragments of at most m_fragment bytes.
    void start_send(Outgoing &o);
    /// Goes on receiving the current message or starts the next; true when one has arrived.
    /// Never blocks, so a stopped sender cannot stop this rank.
    bool receive();
    void handle(int from, int tag, Bytes &&m);
    /// Ends the job when a rank this one listens to has been silent for the timeout.
    void check_heartbeats();
    /// Prints radiant's error line and ends every rank.
    [[noreturn]] void abort_job(const std::string &line);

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
    size_t m_next = 0, m_out = 0, m_in_result = 0;
    std::vector<uint64_t> m_taken;
    std::list<std::pair<int, uint64_t>> m_pending;
    // Another rank's requests and their replies, by ticket.
    uint64_t m_requests = 0, m_replied = 0;
    std::map<uint64_t, std::pair<uint64_t, Bytes>> m_replies;
    std::deque<Bytes> m_broadcasts;
    std::atomic<bool> m_cancel{false};
    std::atomic<std::atomic<bool> *> m_local_flag{nullptr};
    // The message thread's own.
    Incoming m_incoming;
    std::map<int, Bytes> m_partial;
    size_t m_fragment = size_t(1) << 30;
    /// Set when an item on this rank threw: its threads take no more items.
    std::atomic<bool> m_abandon{false};
    std::string m_failure;
    std::vector<bool> m_done_from;
    bool m_acked = false, m_finished = false;
};

} // namespace radiant::mpi
