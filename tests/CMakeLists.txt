include(GoogleTest)

# Every test-only plugin below adds itself to this target (radiant_test_plugin), which every
# test depends on: a new test build needs no hand-kept list.
add_custom_target(radiant-test-plugins)
function(radiant_test_plugin target)
  add_library(${target} MODULE ${ARGN})
  add_dependencies(radiant-test-plugins ${target})
endfunction()

# Test-only plugins: one built for a wrong ABI, and one plugin name built into two folders
# to check the search order.
radiant_test_plugin(test_bad_abi plugins/bad_abi.cpp)
target_link_libraries(test_bad_abi PRIVATE radiant::core)
set_target_properties(test_bad_abi PROPERTIES OUTPUT_NAME badabi PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins/abi)
foreach(variant first second)
  radiant_test_plugin(test_probe_${variant} plugins/probe.cpp)
  target_link_libraries(test_probe_${variant} PRIVATE radiant::core)
  target_compile_definitions(test_probe_${variant} PRIVATE RADIANT_PLUGIN_NAME="probe"
    PROBE_DESCRIPTION="probe from ${variant}")
  set_target_properties(test_probe_${variant} PROPERTIES OUTPUT_NAME probe PREFIX "" SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins/${variant})
endforeach()

# Bad plugins for tests/bad/cases.txt: a library without the entry point, and a plugin whose
# constructor throws.
radiant_test_plugin(test_not_a_plugin plugins/not_a_plugin.cpp)
radiant_test_plugin(test_throwing plugins/throwing.cpp)
target_link_libraries(test_throwing PRIVATE radiant::core)
set_target_properties(test_not_a_plugin PROPERTIES OUTPUT_NAME notaplugin)
set_target_properties(test_throwing PROPERTIES OUTPUT_NAME throwing)
set_target_properties(test_not_a_plugin test_throwing PROPERTIES PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins/bad)

# A variant of any plugin that needs only the core, compiled from SOURCE (relative to the
# repository) with one definition into tests/plugins/FOLDER/NAME.so.
function(radiant_plugin_variant source name define folder)
  radiant_test_plugin(test_${name} ${PROJECT_SOURCE_DIR}/${source})
  target_link_libraries(test_${name} PRIVATE radiant::core)
  target_compile_definitions(test_${name} PRIVATE RADIANT_PLUGIN_NAME="${name}" ${define})
  set_target_properties(test_${name} PROPERTIES OUTPUT_NAME ${name} PREFIX "" SUFFIX ".so"
    CXX_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins/${folder})
endfunction()
# Variants of an integrator, compiled from integrators/INTEGRATOR/INTEGRATOR.cpp with one
# definition into tests/plugins/FOLDER/NAME.so.
function(radiant_integrator_variant integrator name define folder)
  radiant_test_plugin(test_${name} ${PROJECT_SOURCE_DIR}/integrators/${integrator}/${integrator}.cpp)
  target_link_libraries(test_${name} PRIVATE radiant::core)
  target_compile_definitions(test_${name} PRIVATE RADIANT_PLUGIN_NAME="${name}" ${define})
  set_target_properties(test_${name} PROPERTIES OUTPUT_NAME ${name} PREFIX "" SUFFIX ".so"
    CXX_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins/${folder})
endfunction()
# A deliberate error, for the reference tests' power checks.
radiant_integrator_variant(path path_nomis RADIANT_TEST_DROP_NEE_MIS broken)
# The stratified samplers with every draw reusing the first dimension: a deliberate error that
# the sampler tests must catch.
foreach(sampler stratified multijitter ldsampler orthogonal)
  radiant_test_plugin(test_${sampler}_reusedim ${PROJECT_SOURCE_DIR}/plugins/samplers/${sampler}.cpp)
  target_link_libraries(test_${sampler}_reusedim PRIVATE radiant::core)
  target_compile_definitions(test_${sampler}_reusedim PRIVATE
    RADIANT_PLUGIN_NAME="${sampler}_reusedim" RADIANT_TEST_REUSE_DIMENSION)
  set_target_properties(test_${sampler}_reusedim PROPERTIES OUTPUT_NAME ${sampler}_reusedim
    PREFIX "" SUFFIX ".so" CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins/broken)
endforeach()
# Cosine-weighted directions instead of the BSDF's samples: the second estimator that makes
# the references of scenes Mitsuba cannot render (tools/make_radiant_refs.sh).
radiant_integrator_variant(path path_cosine RADIANT_TEST_COSINE_SAMPLING reference)

# The direct integrator with its emitter samples' MIS weight dropped, and Whitted with the
# Fresnel weighting of its reflection/refraction split dropped.
radiant_integrator_variant(direct direct_nomis RADIANT_TEST_DROP_NEE_MIS broken)
radiant_integrator_variant(whitted whitted_nofresnel RADIANT_TEST_DROP_FRESNEL broken)

# Variants of the volumetric path tracer: with next-event estimation's MIS weight dropped (a
# deliberate error for the reference tests), and tracking homogeneous media as heterogeneous
# ones (delta and ratio tracking), to check those estimators against the analytic transmittance.
radiant_integrator_variant(volpath volpath_nomis RADIANT_TEST_DROP_NEE_MIS broken)
radiant_integrator_variant(volpath volpath_tracking RADIANT_TEST_TRACKING reference)
# The same two variants of the volumetric path tracer with spectral MIS.
radiant_integrator_variant(volpathmis volpathmis_nomis RADIANT_TEST_DROP_NEE_MIS broken)
radiant_integrator_variant(volpathmis volpathmis_tracking RADIANT_TEST_TRACKING reference)
# A homogeneous medium with twice its sigma_t as majorant, reported as heterogeneous: tracking
# meets null collisions, and the transmittance is still exp(-sigma_t d).
radiant_test_plugin(test_homogeneous_padded ${PROJECT_SOURCE_DIR}/plugins/media/homogeneous.cpp)
target_link_libraries(test_homogeneous_padded PRIVATE radiant::core)
target_compile_definitions(test_homogeneous_padded PRIVATE
  RADIANT_PLUGIN_NAME="homogeneous_padded" RADIANT_TEST_PADDED_MAJORANT)
set_target_properties(test_homogeneous_padded PROPERTIES OUTPUT_NAME homogeneous_padded PREFIX ""
  SUFFIX ".so" CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins/reference)
# roughdielectric with its transmission 1% too strong, which test-plugin's white furnace must
# reject (tests/test_plugin_checks.cpp).
radiant_test_plugin(test_roughdielectric_gain1pct ${PROJECT_SOURCE_DIR}/materials/roughdielectric.cpp)
target_link_libraries(test_roughdielectric_gain1pct PRIVATE radiant-materials)
target_compile_definitions(test_roughdielectric_gain1pct PRIVATE
  RADIANT_PLUGIN_NAME="roughdielectric_gain1pct" RADIANT_TEST_TRANSMISSION_SCALE=1.01f)
set_target_properties(test_roughdielectric_gain1pct PROPERTIES OUTPUT_NAME roughdielectric_gain1pct
  PREFIX "" SUFFIX ".so" CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins/broken)
# Deliberate errors of the tangent frame for the reference scenes flagged !reject=...: the ply
# mesh, the sphere, the cylinder and the disk with their tangents turned by 90 degrees, and
# normalmap reading its green channel flipped.
radiant_test_plugin(test_ply_tangent90 ${PROJECT_SOURCE_DIR}/plugins/shapes/ply.cpp
  ${PROJECT_SOURCE_DIR}/plugins/shapes/ply_reader.cpp ${PROJECT_SOURCE_DIR}/plugins/shapes/ply_header.cpp
  ${PROJECT_SOURCE_DIR}/plugins/shapes/mesh_file.cpp)
target_link_libraries(test_ply_tangent90 PRIVATE radiant::core TBB::tbb)
target_compile_definitions(test_ply_tangent90 PRIVATE RADIANT_PLUGIN_NAME="ply_tangent90"
  RADIANT_TEST_ROTATE_TANGENT)
foreach(shape sphere cylinder disk)
  radiant_test_plugin(test_${shape}_tangent90 ${PROJECT_SOURCE_DIR}/plugins/shapes/${shape}.cpp)
  target_link_libraries(test_${shape}_tangent90 PRIVATE radiant::core)
  target_compile_definitions(test_${shape}_tangent90 PRIVATE
    RADIANT_PLUGIN_NAME="${shape}_tangent90" RADIANT_TEST_ROTATE_TANGENT)
  set_target_properties(test_${shape}_tangent90 PROPERTIES OUTPUT_NAME ${shape}_tangent90 PREFIX ""
    SUFFIX ".so" CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins/broken)
endforeach()
radiant_test_plugin(test_normalmap_flipgreen ${PROJECT_SOURCE_DIR}/materials/normalmap.cpp)
target_link_libraries(test_normalmap_flipgreen PRIVATE radiant-materials)
target_compile_definitions(test_normalmap_flipgreen PRIVATE RADIANT_PLUGIN_NAME="normalmap_flipgreen"
  RADIANT_TEST_FLIP_GREEN)
set_target_properties(test_ply_tangent90 test_normalmap_flipgreen PROPERTIES PREFIX "" SUFFIX ".so"
  CXX_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins/broken)
set_target_properties(test_ply_tangent90 PROPERTIES OUTPUT_NAME ply_tangent90)
# The volume texture looking up its volume 0.1 off along x, and tabphase with its table
# mirrored (backward read as forward): texture-volume's and media-phases' !reject.
radiant_plugin_variant(plugins/textures/volume_texture.cpp volume_shifted RADIANT_TEST_SHIFT broken)
radiant_plugin_variant(plugins/phase/tabphase.cpp tabphase_mirrored RADIANT_TEST_MIRROR_TABLE broken)
# sdfgrid shading with its gradient where smooth normals are asked for: sdfgrid's !reject.
radiant_test_plugin(test_sdfgrid_analytic ${PROJECT_SOURCE_DIR}/plugins/shapes/sdfgrid.cpp
  ${PROJECT_SOURCE_DIR}/plugins/volumes/vol_file.cpp)
target_link_libraries(test_sdfgrid_analytic PRIVATE radiant::core)
target_compile_definitions(test_sdfgrid_analytic PRIVATE RADIANT_PLUGIN_NAME="sdfgrid_analytic"
  RADIANT_TEST_ANALYTIC_NORMALS)
set_target_properties(test_sdfgrid_analytic PROPERTIES OUTPUT_NAME sdfgrid_analytic PREFIX ""
  SUFFIX ".so" CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins/broken)
set_target_properties(test_normalmap_flipgreen PROPERTIES OUTPUT_NAME normalmap_flipgreen)
# Broken variants of a photon integrator (integrators/photon/SOURCE.cpp with the shared photon
# code and one definition) into tests/plugins/broken/NAME.so.
function(radiant_photon_variant source name define)
  radiant_test_plugin(test_${name} ${PROJECT_SOURCE_DIR}/integrators/photon/${source}.cpp
    ${PROJECT_SOURCE_DIR}/integrators/photon/photons.cpp
    ${PROJECT_SOURCE_DIR}/integrators/photon/photon_map.cpp)
  target_link_libraries(test_${name} PRIVATE radiant::core TBB::tbb)
  target_compile_definitions(test_${name} PRIVATE RADIANT_PLUGIN_NAME="${name}" ${define})
  set_target_properties(test_${name} PROPERTIES OUTPUT_NAME ${name} PREFIX "" SUFFIX ".so"
    CXX_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins/broken)
endfunction()
# SPPM with its density-estimation kernel's normalisation 10% too large.
radiant_photon_variant(sppm sppm_badkernel RADIANT_TEST_KERNEL_SCALE=1.1f)
# ... and 1% too large, which test-plugin's furnaces must reject (tests/test_plugin_checks.cpp).
radiant_photon_variant(sppm sppm_kernel1pct RADIANT_TEST_KERNEL_SCALE=1.01f)
# photonmapper's kernel 1% too large, which test-plugin's furnaces must reject
# (tests/test_plugin_checks.cpp).
radiant_photon_variant(photonmapper photonmapper_kernel1pct RADIANT_TEST_KERNEL_SCALE=1.01f)
# Both photon integrators with the BSSRDF's Sp / pdf weight 10% low.
radiant_photon_variant(photonmapper photonmapper_lowsp RADIANT_TEST_SP_SCALE=0.9f)
radiant_photon_variant(sppm sppm_lowsp RADIANT_TEST_SP_SCALE=0.9f)

add_library(radiant-testlib STATIC common.cpp)
target_link_libraries(radiant-testlib PUBLIC radiant::core radiant-check GTest::gtest Boost::headers)
target_include_directories(radiant-testlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(radiant-testlib PUBLIC
  RADIANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RADIANT_TEST_PLUGINS="${CMAKE_BINARY_DIR}/tests/plugins"
  RADIANT_TEST_OUTPUT="${CMAKE_BINARY_DIR}/tests/output"
  RADIANT_BINARY="$<TARGET_FILE:radiant>")

function(radiant_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE radiant-testlib GTest::gtest_main)
  # Every plugin and the program must be built before tests run.
  get_property(plugins GLOBAL PROPERTY RADIANT_PLUGINS)
  add_dependencies(${name} radiant radiant-test-plugins ${plugins})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# The plugin ABI contract (core/abi-hashes.txt); reads only the SDK headers, so it needs no plugins.
add_executable(test_abi test_abi.cpp)
target_link_libraries(test_abi PRIVATE radiant::core GTest::gtest_main)
target_compile_definitions(test_abi PRIVATE RADIANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_abi DISCOVERY_TIMEOUT 60)

radiant_test(test_transform)
radiant_test(test_warp)
radiant_test(test_parser)
radiant_test(test_plugins)
radiant_test(test_plugin_checks)
radiant_test(test_render)
radiant_test(test_progressive)
radiant_test(test_cli)
radiant_test(test_analytic)
radiant_test(test_whitted)
radiant_test(test_scale)
radiant_test(test_emitters)
radiant_test(test_pay_for_use)
radiant_test(test_moment)
radiant_test(test_image_io)
radiant_test(test_compare)
radiant_test(test_reference)
radiant_test(test_hide_emitters)
radiant_test(test_shapes)
radiant_test(test_cylinder_instance)
radiant_test(test_serialized)
radiant_test(test_ply)
radiant_test(test_png)
target_link_libraries(test_png PRIVATE PNG::PNG ZLIB::ZLIB)
target_link_libraries(test_ply PRIVATE TBB::tbb)
radiant_test(test_spot_projector)
target_link_libraries(test_serialized PRIVATE ZLIB::ZLIB)
radiant_test(test_bsdfs)
radiant_test(test_principled)
radiant_test(test_principledthin)
radiant_test(test_plastics)

# The installed SDK and the plugin template (see tests/sdk/test_sdk.sh).
add_test(NAME sdk.InstallBuildTemplateAndTestPlugins
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk/test_sdk.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/tests/output/sdk)
radiant_test(test_dielectrics)
radiant_test(test_wrappers)
radiant_test(test_bad_inputs)
radiant_test(test_hard)
radiant_test(test_textures)
radiant_test(test_phong_blinnphong_roughdiffuse)
radiant_test(test_media)
radiant_test(test_volumes)
radiant_test(test_heterogeneous)
radiant_test(test_medium_checks)
radiant_test(test_subsurface)
radiant_test(test_subsurface_rough)
radiant_test(test_subsurface_photon)
radiant_test(test_radiosity)
# The radiosity tests call the mesher, form factors and solvers directly.
target_sources(test_radiosity PRIVATE
  ${PROJECT_SOURCE_DIR}/integrators/radiosity/mesher.cpp
  ${PROJECT_SOURCE_DIR}/integrators/radiosity/formfactor.cpp
  ${PROJECT_SOURCE_DIR}/integrators/radiosity/progressive.cpp
  ${PROJECT_SOURCE_DIR}/integrators/radiosity/hierarchical.cpp
  ${PROJECT_SOURCE_DIR}/integrators/radiosity/stochastic.cpp
  ${PROJECT_SOURCE_DIR}/integrators/radiosity/solution_io.cpp)
target_include_directories(test_radiosity PRIVATE ${PROJECT_SOURCE_DIR}/integrators/radiosity)
target_link_libraries(test_radiosity PRIVATE TBB::tbb)
radiant_test(test_photon)
# The photon helpers (record, tracing, k-d tree) are tested directly.
target_sources(test_photon PRIVATE ${PROJECT_SOURCE_DIR}/integrators/photon/photons.cpp
  ${PROJECT_SOURCE_DIR}/integrators/photon/photon_map.cpp)
target_include_directories(test_photon PRIVATE ${PROJECT_SOURCE_DIR}/integrators/photon)
target_link_libraries(test_photon PRIVATE TBB::tbb)
radiant_test(test_direct_ptracer_aov)
radiant_test(test_sensors)
radiant_test(test_spectrum)
radiant_test(test_filters)
radiant_test(test_depth)
radiant_test(test_samplers)
radiant_test(test_cluster)
target_link_libraries(test_cluster PRIVATE TBB::tbb)

# The distributed render under mpirun (tests/mpi/test_mpi.sh), wherever libradiant-mpi is built
# (tools/setup.sh builds it); each mpirun is bounded by its own --timeout.
if(TARGET radiant-mpi)
  foreach(case identical_path identical_ptracer identical_others photons power progressive
          killed stopped_worker stopped_root scene_error)
    add_test(NAME mpi.${case}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/test_mpi.sh ${CMAKE_BINARY_DIR}
              ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tests/output/mpi/${case} ${case})
    set_tests_properties(mpi.${case} PROPERTIES TIMEOUT 900)
  endforeach()
endif()
