radiant_add_plugin(perspective SOURCES perspective.cpp)
radiant_add_plugin(thinlens SOURCES thinlens.cpp)
radiant_add_plugin(orthographic SOURCES orthographic.cpp)
radiant_add_plugin(radiancemeter SOURCES radiancemeter.cpp)
