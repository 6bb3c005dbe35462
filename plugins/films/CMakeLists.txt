radiant_add_plugin(hdrfilm SOURCES hdrfilm.cpp)
