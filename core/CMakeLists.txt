add_library(radiant-core SHARED
  src/checkpoint.cpp
  src/cluster.cpp
  src/compare.cpp
  src/converge.cpp
  src/discrete.cpp
  src/emitter.cpp
  src/error.cpp
  src/error_estimate.cpp
  src/exr_file.cpp
  src/film.cpp
  src/image_io.cpp
  src/integrator.cpp
  src/medium.cpp
  src/mitsuba_criterion.cpp
  src/mitsuba_plugins.cpp
  src/mesh.cpp
  src/object.cpp
  src/parser.cpp
  src/png_file.cpp
  src/plugin.cpp
  src/properties.cpp
  src/ray.cpp
  src/scene.cpp
  src/sensor.cpp
  src/shape.cpp
  src/spectrum.cpp
  src/spectrum_types.cpp
  src/texture.cpp
  src/transform.cpp
  src/volume.cpp
  src/warp.cpp
  src/xml_values.cpp)
add_library(radiant::core ALIAS radiant-core)
# Calls between the core's own functions (spawn_ray to offset_ray_origin, the warps) may be
# inlined: nothing interposes the core's symbols.
target_compile_options(radiant-core PRIVATE -fno-semantic-interposition)
# include/ is the SDK that plugins see (installed); internal/ holds the scene loader and the
# image comparison, which the program and the tests use but plugins do not.
target_include_directories(radiant-core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>
  $<INSTALL_INTERFACE:include>)
set_target_properties(radiant-core PROPERTIES EXPORT_NAME core)
target_compile_definitions(radiant-core PUBLIC RADIANT_VERSION="${PROJECT_VERSION}")
target_link_libraries(radiant-core
  PUBLIC fmt::fmt
  PRIVATE Boost::headers embree TBB::tbb pugixml::pugixml PkgConfig::OpenEXR PNG::PNG
          ${CMAKE_DL_LIBS})

# OpenImageIO (some 260 libraries) and OpenColorIO, loaded by image_io.cpp only when a file
# other than EXR or PNG is read, or an image is written display-referred.
add_library(radiant-images MODULE src/image_module.cpp)
# It takes radiant::Error from the libradiant-core that loaded it (linking the core here would
# make the two depend on each other), and is built with the core.
target_include_directories(radiant-images PRIVATE include)
target_link_libraries(radiant-images PRIVATE fmt::fmt PkgConfig::OIIO PkgConfig::OCIO)
add_dependencies(radiant-core radiant-images)

# MPI (Open MPI's libraries), loaded by cluster.cpp only when the program runs under an MPI
# launcher: a plain run maps none of it.
option(RADIANT_MPI "Build libradiant-mpi.so, for rendering across MPI ranks (mpirun, srun)" OFF)
if(RADIANT_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(radiant-mpi MODULE mpi/mpi_cluster.cpp mpi/mpi_messages.cpp)
  target_link_libraries(radiant-mpi PRIVATE radiant-core MPI::MPI_CXX TBB::tbb)
  install(TARGETS radiant-mpi LIBRARY DESTINATION lib)
endif()

# The OpenColorIO config sits in share/ beside the program, where image_io.cpp looks for it.
configure_file(ocio/config.ocio ${CMAKE_BINARY_DIR}/share/radiant/ocio/config.ocio COPYONLY)
configure_file(ocio/luts/filmic.spi1d ${CMAKE_BINARY_DIR}/share/radiant/ocio/luts/filmic.spi1d
               COPYONLY)

install(TARGETS radiant-core EXPORT radiantTargets LIBRARY DESTINATION lib)
install(TARGETS radiant-images LIBRARY DESTINATION lib)
install(DIRECTORY include/radiant DESTINATION include)
install(DIRECTORY ocio/ DESTINATION share/radiant/ocio)

add_subdirectory(cli)
