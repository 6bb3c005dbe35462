#include "photon_map.h"

namespace radiant::photon {

namespace {

/// k nearest within a maximum squared distance: nanoflann's KNN set, started at the bound.
class BoundedKnn {
public:
    using DistanceType = float;
    BoundedKnn(size_t k, float r2, PhotonMap::Neighbour *out) : m_k(k), m_r2(r2), m_out(out) {}
    size_t size() const { return m_n; }
    bool full() const { return m_n == m_k; }
    float worstDist() const { return m_n == m_k ? m_out[m_n - 1].d2 : m_r2; }
    bool addPoint(float d2, uint32_t index) {
        if (d2 >= worstDist()) return true;
        size_t i = m_n < m_k ? m_n++ : m_n - 1;
        // Insertion into the sorted list; ties keep the earlier photon first.
        for (; i > 0 && m_out[i - 1].d2 > d2; --i) m_out[i] = m_out[i - 1];
        m_out[i] = {index, d2};
        return true;
    }

private:
    size_t m_k, m_n = 0;
    float m_r2;
    PhotonMap::Neighbour *m_out;
};

} // namespace

PhotonMap::PhotonMap(std::vector<PhotonRecord> records, uint64_t emitted)
    : m_records(std::move(records)), m_emitted(emitted) {
    if (m_records.empty()) return;
    m_tree = std::make_unique<Tree>(3, *this, nanoflann::KDTreeSingleIndexAdaptorParams(8));
    m_tree->buildIndex();
    // The records in the tree's order, so that a leaf's photons lie side by side: a lookup
    // then reads a few cache lines instead of one per photon. The tree and its traversal are
    // unchanged, so every lookup finds the same photons in the same order.
    std::vector<PhotonRecord> ordered(m_records.size());
    for (size_t i = 0; i < ordered.size(); ++i) {
        ordered[i] = m_records[m_tree->vAcc[i]];
        m_tree->vAcc[i] = uint32_t(i);
    }
    m_records = std::move(ordered);
}

size_t PhotonMap::index_bytes() const {
    return m_tree ? m_tree->usedMemory(*m_tree) : 0;
}

size_t PhotonMap::nearest(Point3f p, size_t k, float r2, Neighbour *out) const {
    if (!m_tree || k == 0 || !(r2 > 0)) return 0;
    BoundedKnn result(k, r2, out);
    float q[3] = {p.x, p.y, p.z};
    m_tree->findNeighbors(result, q, nanoflann::SearchParams());
    return result.size();
}

} // namespace radiant::photon
