include(GoogleTest)

# Test environment: shared scenes folder, whether its absence fails, and validation layers on
# for every test that touches Vulkan (a validation message fails the test).
set(CURTAIN_TEST_DEFS
    CURTAIN_SCENES_DIR="${CURTAIN_SCENES_DIR}"
    CURTAIN_REQUIRE_SCENES=$<BOOL:${CURTAIN_REQUIRE_SCENES}>
    CURTAIN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    CURTAIN_BINARY="${CMAKE_BINARY_DIR}/curtain")
# One variable only: gtest_discover_tests splits a list here and loses the LABELS after it.
set(CURTAIN_TEST_ENV "CURTAIN_VALIDATION=1")

# One test executable per folder: tests/<group>/*.cpp -> test_<group>.
function(curtain_test_group group)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${group}/*.cpp)
  if(NOT sources)
    return()
  endif()
  foreach(lib IN LISTS ARG_LIBS)
    if(NOT TARGET ${lib})
      # Never skip a test group silently: a missing library is a build error.
      message(FATAL_ERROR "test group '${group}' needs target '${lib}', which does not exist")
    endif()
  endforeach()
  # The GPU-against-oracle adapters of the one image comparison (support/image_compare.h).
  if(group STREQUAL "gpu" OR group STREQUAL "effects")
    list(APPEND sources ${CMAKE_CURRENT_SOURCE_DIR}/support/oracle_images.cpp)
  endif()
  add_executable(test_${group} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/support/image_compare.cpp)
  target_include_directories(test_${group} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_${group} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${group} PRIVATE ${CURTAIN_TEST_DEFS})
  target_compile_options(test_${group} PRIVATE ${CURTAIN_WARNINGS})
  if(group STREQUAL "cli" OR group STREQUAL "gpu" OR group STREQUAL "window")
    add_dependencies(test_${group} curtain)
  endif()
  # TIMEOUT: Variants.NoSceneLacksAFeatureItUses compiles one kernel per feature bit and scene
  # (~110 pipelines) and ran past 900 s on the 2-core CI machine once glTF, texture and
  # environment code joined the full variant.
  gtest_discover_tests(test_${group} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "${CURTAIN_TEST_ENV}" LABELS ${group} TIMEOUT 1800)
endfunction()

# Test kernels (tests/shaders/*.comp), embedded like the renderer's.
file(GLOB CURTAIN_TEST_KERNELS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp)
if(CURTAIN_TEST_KERNELS)
  curtain_add_shaders(curtain_test_shaders ${CURTAIN_TEST_KERNELS})
endif()

curtain_test_group(core LIBS curtain_core)
curtain_test_group(sampling LIBS curtain_core)
curtain_test_group(import LIBS curtain_core)
curtain_test_group(oracle LIBS curtain_oracle)
if(TARGET curtain)
  curtain_test_group(gpu LIBS curtain_render curtain_oracle)
  curtain_test_group(cli LIBS curtain_core)
  curtain_test_group(window LIBS curtain_window)
  curtain_test_group(embree LIBS curtain_render curtain_embree)
  curtain_test_group(shaderlib LIBS curtain_render curtain_oracle curtain_test_shaders)
  curtain_test_group(stability LIBS curtain_render curtain_oracle curtain_test_shaders)
  curtain_test_group(effects LIBS curtain_render curtain_oracle)
  curtain_test_group(heightfield LIBS curtain_render curtain_oracle)
  curtain_test_group(convergence LIBS curtain_report curtain_oracle)
  # Every Khronos sample in ../shared/scenes/gltf renders with default settings, neither black nor
  # blown out nor refused (tools/gltf_gallery.py --check; the README's sheet is the same tool at a
  # larger size). A missing folder is a skip, except in CI (CURTAIN_REQUIRE_SCENES).
  set(GALLERY_SKIP "--skip-missing")
  if(CURTAIN_REQUIRE_SCENES)
    set(GALLERY_SKIP "")
  endif()
  add_test(NAME gltf_gallery
           COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/gltf_gallery.py $<TARGET_FILE:curtain>
                   ${CURTAIN_SCENES_DIR}/gltf ${CMAKE_BINARY_DIR}/test-output/gallery/gltf_samples.png
                   --size 64x48 --spp 2 --check ${GALLERY_SKIP})
  set_tests_properties(gltf_gallery PROPERTIES LABELS gallery SKIP_RETURN_CODE 77 TIMEOUT 900)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-output/gallery)

  # Cross-check against Mitsuba 3 (tools/crosscheck, label crosscheck): crosscheck_setup makes or
  # reuses the venv under the build folder (PyPI, and apt-get for libllvm19 the first time); each
  # scene test renders with curtain and with a Whitted integrator on Mitsuba's API and compares
  # per pixel. A set-up that fails is a failure in CI (CI=true) and a skip elsewhere (design.md).
  set(CROSSCHECK_DIR ${CMAKE_SOURCE_DIR}/tools/crosscheck)
  set(CROSSCHECK_VENV ${CMAKE_BINARY_DIR}/crosscheck-venv)
  add_test(NAME crosscheck_setup COMMAND ${CROSSCHECK_DIR}/ctest_crosscheck.sh setup ${CROSSCHECK_VENV})
  set_tests_properties(crosscheck_setup PROPERTIES LABELS crosscheck FIXTURES_SETUP crosscheck_venv
                       SKIP_RETURN_CODE 77 TIMEOUT 900)
  foreach(scene diffuse_point mirror dielectric area_light environment_constant environment_map)
    add_test(NAME crosscheck_${scene}
             COMMAND ${CROSSCHECK_DIR}/ctest_crosscheck.sh scene ${CROSSCHECK_VENV} $<TARGET_FILE:curtain>
                     ${CMAKE_BINARY_DIR}/Testing/crosscheck ${scene})
    set_tests_properties(crosscheck_${scene} PROPERTIES LABELS crosscheck FIXTURES_REQUIRED crosscheck_venv
                         SKIP_RETURN_CODE 77 TIMEOUT 600)
  endforeach()

  # Instancing (docs/instancing.md): a 100 x 100 grid of instances of an 80,000-triangle sphere
  # renders at 320x240 in under 2 GiB of resident memory (7.9e8 triangles if flattened).
  add_test(NAME instance_grid_memory
           COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/instancing/test_grid_memory.py
                   $<TARGET_FILE:curtain> ${CMAKE_BINARY_DIR}/test-output/instance_grid)
  set_tests_properties(instance_grid_memory PROPERTIES LABELS instancing TIMEOUT 600)

  # Scale-out (issue 22, label slurm; tools/slurm, tools/k8s, tests/slurm): the index-to-range
  # mapping Slurm and Kubernetes share, and a 4-task job array + dependent merge on a real
  # single-node Slurm that the test starts and stops, compared with one machine's render. Needs root
  # for the daemons: skipped without it, except in CI (CI=true), where that fails.
  add_test(NAME slurm_task_range COMMAND ${CMAKE_SOURCE_DIR}/tests/slurm/test_task_range.sh ${CMAKE_SOURCE_DIR})
  set_tests_properties(slurm_task_range PROPERTIES LABELS slurm TIMEOUT 300)
  add_test(NAME slurm_split_render
           COMMAND ${CMAKE_SOURCE_DIR}/tests/slurm/test_slurm_render.sh $<TARGET_FILE:curtain>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/Testing/slurm)
  set_tests_properties(slurm_split_render PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

