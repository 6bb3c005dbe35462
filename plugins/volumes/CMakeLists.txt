radiant_add_plugin(constvolume SOURCES constvolume.cpp)
radiant_add_plugin(gridvolume SOURCES gridvolume.cpp vol_file.cpp)
