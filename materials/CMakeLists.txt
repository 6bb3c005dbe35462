radiant_add_plugin(diffuse SOURCES diffuse.cpp)
