radiant_add_plugin(path SOURCES path.cpp)
