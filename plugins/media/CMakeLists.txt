radiant_add_plugin(homogeneous SOURCES homogeneous.cpp)
