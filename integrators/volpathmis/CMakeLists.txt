radiant_add_plugin(volpathmis SOURCES volpathmis.cpp)
