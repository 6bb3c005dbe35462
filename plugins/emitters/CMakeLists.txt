radiant_add_plugin(area SOURCES area.cpp)
radiant_add_plugin(point SOURCES point.cpp)
radiant_add_plugin(constant SOURCES constant.cpp)
