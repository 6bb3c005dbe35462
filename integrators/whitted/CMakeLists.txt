radiant_add_plugin(whitted SOURCES whitted.cpp)
