radiant_add_plugin(depth SOURCES depth.cpp)
