# Photon tracing, the photon record and the k-d tree are shared by both plugins.
radiant_add_plugin(photonmapper SOURCES photonmapper.cpp photons.cpp photon_map.cpp LIBS TBB::tbb)
radiant_add_plugin(sppm SOURCES sppm.cpp photons.cpp LIBS TBB::tbb)
