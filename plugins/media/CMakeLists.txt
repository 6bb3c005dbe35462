radiant_add_plugin(homogeneous SOURCES homogeneous.cpp)
radiant_add_plugin(heterogeneous SOURCES heterogeneous.cpp)
