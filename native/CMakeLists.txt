# The C++ core: knows nothing of Python or Blender. CGAL stays inside src/*.cpp.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)

add_library(planar_sections_core STATIC
  src/errors.cpp
  src/mesh/mesh.cpp
  src/mesh/mesh_io.cpp
  src/planes/plane.cpp
  src/planes/regular_planes.cpp
  src/sections/polygon.cpp
  src/sections/build_section.cpp
  src/sections/triangle_tree.cpp
  src/sections/plane_mesh_intersection.cpp
  src/sections/contour_chaining.cpp
  src/sections/contour_nesting.cpp
  src/sections/triangulate_section.cpp
  src/sections/extrude_section.cpp
  src/sections/slicer.cpp
  # assembly (issue 4: slits, assembly checks)
  src/assembly/section_intersection.cpp
  src/assembly/polygon_booleans.cpp
  src/assembly/slits.cpp
  src/assembly/assembly_checks.cpp
  src/assembly/stability.cpp
  src/sheets/nest_parts.cpp
  # physics (issue 5: equilibrium, plate stress)
  src/physics/material.cpp
  src/physics/plate_assembly.cpp
  src/physics/equilibrium.cpp
  src/physics/plate_stress.cpp
  # features and plane space (issue 3: automatic minimal planar sections)
  src/features/feature.cpp
  src/features/normalization.cpp
  src/features/principal_axes.cpp
  src/features/surface_distance.cpp
  src/features/reflective_symmetry.cpp
  src/features/symmetry_voting.cpp
  src/features/rotational_symmetry.cpp
  src/features/segmentation.cpp
  src/features/ridges.cpp
  src/features/extract_features.cpp
  src/plane_space/plane_coordinates.cpp
  src/plane_space/plane_space.cpp
  src/plane_space/greedy_selection.cpp
  src/plane_space/plane_refinement.cpp
  src/plane_space/minimal_sections.cpp
  # scenes (issue 6, thesis Chapter 7)
  src/scenes/scanimation.cpp
  src/scenes/silhouette.cpp
  src/scenes/polypostor_planes.cpp
)
target_include_directories(planar_sections_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Clipper (Debian's libpolyclipping-dev) for polygon booleans and offsets: slits, kerf.
find_path(POLYCLIPPING_INCLUDE_DIR polyclipping/clipper.hpp REQUIRED)
find_library(POLYCLIPPING_LIBRARY polyclipping REQUIRED)
target_link_libraries(planar_sections_core PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL Threads::Threads)
target_include_directories(planar_sections_core PRIVATE ${POLYCLIPPING_INCLUDE_DIR})
target_link_libraries(planar_sections_core PRIVATE ${POLYCLIPPING_LIBRARY})
target_compile_options(planar_sections_core PRIVATE -Wall -Wextra)
# libnest2d (Debian's libnest2d-dev, header-only; Clipper geometry, NLopt optimiser) for true-shape
# nesting of cut-sheet parts; only src/sheets/nest_parts.cpp includes it.
find_path(LIBNEST2D_INCLUDE_DIR libnest2d/libnest2d.hpp REQUIRED)
find_library(NLOPT_LIBRARY nlopt REQUIRED)
set_source_files_properties(src/sheets/nest_parts.cpp PROPERTIES COMPILE_DEFINITIONS
  "LIBNEST2D_THREADING_std;LIBNEST2D_GEOMETRIES_clipper;LIBNEST2D_OPTIMIZER_nlopt"
  COMPILE_OPTIONS "-Wno-unused-parameter;-Wno-sign-compare;-Wno-deprecated-copy")
target_include_directories(planar_sections_core PRIVATE ${LIBNEST2D_INCLUDE_DIR})
target_link_libraries(planar_sections_core PRIVATE ${NLOPT_LIBRARY})

if(PS_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_executable(planar_sections_tests
    tests/shapes.cpp
    tests/mesh/test_mesh.cpp
    tests/mesh/test_mesh_io.cpp
    tests/planes/test_plane.cpp
    tests/planes/test_regular_planes.cpp
    tests/sections/test_slicer.cpp
    tests/sections/test_contour_nesting.cpp
    tests/sections/test_extrude_section.cpp
    # assembly (issue 4)
    tests/assembly/test_section_intersection.cpp
    tests/assembly/test_polygon_booleans.cpp
    tests/assembly/test_slits.cpp
    tests/assembly/test_assembly_checks.cpp
    tests/assembly/test_stability.cpp
    tests/sheets/test_nest_parts.cpp
    # physics (issue 5)
    tests/physics/test_equilibrium.cpp
    tests/physics/test_plate_stress.cpp
    # features and plane space (issue 3)
    tests/features/test_features.cpp
    tests/plane_space/test_plane_space.cpp
    tests/plane_space/test_minimal_sections.cpp
    # scenes (issue 6)
    tests/scenes/test_scanimation.cpp
    tests/scenes/test_silhouette.cpp
    tests/scenes/test_polypostor_planes.cpp
  )
  target_link_libraries(planar_sections_tests PRIVATE planar_sections_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(planar_sections_tests PRIVATE
    PS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  include(GoogleTest)
  gtest_discover_tests(planar_sections_tests DISCOVERY_TIMEOUT 60)
  # physics benchmark (issue 5), run by hand: build/native/bench_physics (see docs/benchmarks.md)
  add_executable(bench_physics ../benchmarks/bench_physics.cpp)
  target_include_directories(bench_physics PRIVATE tests)
  target_link_libraries(bench_physics PRIVATE planar_sections_core)
  # MPS benchmark and explainer (issue 3), run by hand: build/native/bench_mps MODEL.off ...
  add_executable(bench_mps ../benchmarks/bench_mps.cpp tests/shapes.cpp)
  target_include_directories(bench_mps PRIVATE tests)
  target_compile_definitions(bench_mps PRIVATE PS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(bench_mps PRIVATE planar_sections_core)
endif()

if(PS_BUILD_PYTHON)
  # Blender 3.4 on Debian 12 runs the system Python 3.11: build against it, not a pyenv.
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
  find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(_core MODULE python/module.cpp)
  target_link_libraries(_core PRIVATE planar_sections_core)
  set(PS_ADDON_DIR ${PROJECT_SOURCE_DIR}/addon/planar_sections)
  set_target_properties(_core PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${PS_ADDON_DIR}
    LIBRARY_OUTPUT_DIRECTORY_RELEASE ${PS_ADDON_DIR})
endif()
