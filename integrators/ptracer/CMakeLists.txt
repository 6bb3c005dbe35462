radiant_add_plugin(ptracer SOURCES ptracer.cpp)
