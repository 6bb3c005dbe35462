// The message thread of an MPI rank (see mpi_cluster.h): every send and receive, the
// heartbeat, and the end of the job, whether every rank finished or one failed or fell silent.
#include "mpi_cluster.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace radiant::mpi {

void MpiCluster::loop() {
    // An exception here (a result that cannot be read, memory) must end the job with its line,
    // not std::terminate.
    try {
        run_loop();
    } catch (const std::exception &e) {
        abort_job(e.what());
    }
}

void MpiCluster::run_loop() {
    double last_beat = 0, failed_at = 0;
    bool cancel_sent = false, interrupt_sent = false;
    std::list<Outgoing> in_flight;
    for (;;) {
        std::deque<Outgoing> out;
        std::string failure;
        bool finished = false, parted = false;
        {
            std::unique_lock lock(m_mutex);
            if (m_rank == 0) serve_requests();
            out.swap(m_outbox);
            failure = m_failure;
            finished =
                std::all_of(m_done_from.begin(), m_done_from.end(), [](bool b) { return b; });
            parted = m_rank == 0 ? m_acked : m_done_from[0];
        }
        if (!failure.empty()) {
            if (m_rank == 0) abort_job(failure);
            if (failed_at == 0) {
                failed_at = seconds();
                out.push_back(
                    {0, Failure,
                     Bytes(reinterpret_cast<const std::byte *>(failure.data()),
                           reinterpret_cast<const std::byte *>(failure.data()) + failure.size())});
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
        const std::atomic<bool> *local = m_local_flag.load();
        const bool flagged = local && local->load();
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
            start_send(in_flight.back());
        }
        for (auto it = in_flight.begin(); it != in_flight.end();) {
            int done = 0;
            MPI_Testall(int(it->requests.size()), it->requests.data(), &done, MPI_STATUSES_IGNORE);
            it = done ? in_flight.erase(it) : std::next(it);
        }
        bool any = false;
        while (receive()) any = true;
        check_heartbeats();
        if (finished && m_rank == 0 && !m_acked) {
            // Every rank has finished: tell them, then end once the messages are out.
            m_acked = true;
            for (int r = 1; r < m_size; ++r) send(r, Done, {});
            continue;
        }
        if (parted && in_flight.empty()) {
            std::lock_guard lock(m_mutex);
            if (m_outbox.empty()) {
                m_finished = true;
                m_changed.notify_all();
                return;
            }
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

void MpiCluster::start_send(Outgoing &o) {
    // MPI counts in int: a message longer than a fragment goes as Fragment messages and a last
    // piece with its own tag, which the receiver joins (one sender's messages arrive in order).
    const size_t size = o.data.size(),
                 pieces = std::max<size_t>(1, (size + m_fragment - 1) / m_fragment);
    o.requests.assign(pieces, MPI_REQUEST_NULL);
    for (size_t k = 0; k < pieces; ++k) {
        const size_t at = k * m_fragment, n = std::min(m_fragment, size - std::min(size, at));
        MPI_Isend(o.data.data() + at, int(n), MPI_BYTE, o.dest, k + 1 < pieces ? Fragment : o.tag,
                  MPI_COMM_WORLD, &o.requests[k]);
    }
}

bool MpiCluster::receive() {
    Incoming &in = m_incoming;
    if (in.request == MPI_REQUEST_NULL) {
        int flag = 0;
        MPI_Message msg;
        MPI_Status status;
        MPI_Improbe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &msg, &status);
        if (!flag) return false;
        int count = 0;
        MPI_Get_count(&status, MPI_BYTE, &count);
        in.source = status.MPI_SOURCE, in.tag = status.MPI_TAG;
        in.data.assign(size_t(count), std::byte(0));
        in.started = seconds();
        MPI_Imrecv(in.data.data(), count, MPI_BYTE, &msg, &in.request);
    }
    // One message at a time, without waiting for it: the loop goes on sending heartbeats
    // while a long one arrives.
    int done = 0;
    MPI_Test(&in.request, &done, MPI_STATUS_IGNORE);
    if (!done) return false;
    in.request = MPI_REQUEST_NULL;
    m_last_seen[in.source] = seconds();
    Bytes &partial = m_partial[in.source];
    if (in.tag == Fragment) {
        partial.insert(partial.end(), in.data.begin(), in.data.end());
        return true;
    }
    Bytes data = std::move(in.data);
    if (!partial.empty()) {
        partial.insert(partial.end(), data.begin(), data.end());
        data = std::move(partial);
        partial = {};
    }
    if (in.tag != Heartbeat) handle(in.source, in.tag, std::move(data));
    return true;
}

void MpiCluster::handle(int from, int tag, Bytes &&m) {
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
        if (!items) break; // the batch was given up after an error here
        ++m_in_result;
        lock.unlock();
        items->result(size_t(field(m, 1)), from, payload(m, 2));
        lock.lock();
        --m_in_result, --m_out;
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
        if (std::atomic<bool> *local = m_local_flag.load()) local->store(true);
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

void MpiCluster::check_heartbeats() {
    const double now = seconds();
    // This rank was itself stopped (SIGSTOP, then SIGCONT as the job ends) or starved for
    // seconds: its own silence is no sign that the others stopped.
    if (now - m_last_check > 2) m_last_seen.assign(m_size, now);
    m_last_check = now;
    for (int r = 0; r < m_size; ++r) {
        if (r == m_rank || (m_rank != 0 && r != 0)) continue;
        // While a long message arrives (for as long as 10 MB/s would take) this rank reads no
        // other: its sender's and everyone's silence is no news.
        if (m_incoming.request != MPI_REQUEST_NULL &&
            now - m_incoming.started < m_timeout + double(m_incoming.data.size()) / 1e7)
            continue;
        if (now - m_last_seen[r] > m_timeout)
            abort_job(fmt::format("rank {} stopped responding (no message for {:.0f} s); "
                                  "ending the render",
                                  r, now - m_last_seen[r]));
    }
}

void MpiCluster::abort_job(const std::string &line) {
    std::fprintf(stderr, "radiant: error: %s\n", line.c_str());
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, 1);
    std::_Exit(1);
}

} // namespace radiant::mpi
