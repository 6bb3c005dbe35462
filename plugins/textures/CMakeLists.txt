radiant_add_plugin(bitmap SOURCES bitmap.cpp LIBS PkgConfig::OIIO)
