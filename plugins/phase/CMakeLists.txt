radiant_add_plugin(isotropic SOURCES isotropic.cpp)
radiant_add_plugin(hg SOURCES hg.cpp)
