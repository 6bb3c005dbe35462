radiant_add_plugin(volpath SOURCES volpath.cpp)
