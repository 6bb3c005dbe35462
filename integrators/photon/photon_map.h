// A photon map: the records in a k-d tree (nanoflann, built once, read by every thread),
// answering "the k nearest photons within radius r".
#pragma once

#include "photons.h"

#include <nanoflann.hpp>

#include <memory>

namespace radiant::photon {

class PhotonMap {
public:
    /// `emitted`: photons shot to make `records` (estimates divide their flux by it).
    PhotonMap(std::vector<PhotonRecord> records, uint64_t emitted);
    /// The tree refers to the map, which therefore stays where it was built.
    PhotonMap(const PhotonMap &) = delete;
    PhotonMap &operator=(const PhotonMap &) = delete;
    size_t size() const { return m_records.size(); }
    uint64_t emitted() const { return m_emitted; }
    const PhotonRecord &operator[](size_t i) const { return m_records[i]; }
    /// Bytes of the records, and of the index over them (reported separately).
    size_t record_bytes() const { return m_records.size() * sizeof(PhotonRecord); }
    size_t index_bytes() const;

    struct Neighbour {
        uint32_t index;
        float d2;
    };
    /// Up to `k` photons nearest to `p` closer than sqrt(r2), nearest first; returns how many.
    size_t nearest(Point3f p, size_t k, float r2, Neighbour *out) const;

    // nanoflann's dataset interface.
    size_t kdtree_get_point_count() const { return m_records.size(); }
    float kdtree_get_pt(size_t i, size_t dim) const { return m_records[i].p[int(dim)]; }
    template <class BBox>
    bool kdtree_get_bbox(BBox &) const {
        return false;
    }

private:
    using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PhotonMap>,
                                                     PhotonMap, 3, uint32_t>;
    std::vector<PhotonRecord> m_records;
    uint64_t m_emitted;
    std::unique_ptr<Tree> m_tree;
};

} // namespace radiant::photon
